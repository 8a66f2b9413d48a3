#include "ov9d/io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include "io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using io_test::folder_entries;
using io_test::get_file;
using io_test::TempDir;

TEST(AtomicFile, WritesExactBytesAndLeavesNoTemporary) {
    TempDir dir;
    const std::string path = dir / "scene_gt.json";
    const std::string bytes("{\n  \"0\": []\n}\0tail", 18);  // embedded NUL survives
    write_file_atomic(path, bytes);
    EXPECT_EQ(get_file(path), bytes);
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"scene_gt.json"});
}

TEST(AtomicFile, OverwriteReplacesContent) {
    TempDir dir;
    const std::string path = dir / "a.txt";
    write_file_atomic(path, "a much longer first version\n");
    write_file_atomic(path, "short");
    EXPECT_EQ(get_file(path), "short");
    write_file_atomic(path, "");
    EXPECT_EQ(get_file(path), "");
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, MissingFolderThrowsNamingPathAndLeavesNothing) {
    TempDir dir;
    const std::string path = dir / "no_such_folder/scene_gt.json";
    try {
        write_file_atomic(path, "x");
        FAIL() << "expected ov9d::Error";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
        EXPECT_NE(e.reason().find("No such file or directory"), std::string::npos) << e.reason();
    }
    EXPECT_TRUE(folder_entries(dir.path()).empty());
}

TEST(AtomicFile, RenameOntoFolderFailsAndRemovesTemporary) {
    TempDir dir;
    std::filesystem::create_directories(dir / "target/inner");
    EXPECT_THROW(write_file_atomic(dir / "target", "x"), Error);
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"target"});
    EXPECT_EQ(folder_entries(dir / "target"), std::vector<std::string>{"inner"});
}

TEST(AtomicFile, TempPathIsHiddenBesideTargetWithSameExtension) {
    const std::string temp = temp_path_for("/data/ds/000001/depth/000007.png");
    const std::string pid = std::to_string(::getpid());
    EXPECT_EQ(temp.rfind("/data/ds/000001/depth/.000007.png.tmp." + pid + ".", 0), 0u) << temp;
    EXPECT_EQ(temp.substr(temp.size() - 4), ".png");
    EXPECT_EQ(std::filesystem::path(temp_path_for("models_info.json")).parent_path(), "");
    // Unique per thread: two threads writing the same target must not share a temporary.
    std::string other;
    std::thread([&] { other = temp_path_for("/data/ds/000001/depth/000007.png"); }).join();
    EXPECT_NE(other, temp);
    // A name near the file-system limit still gives a usable temporary name.
    const std::string long_name(250, 'n');
    EXPECT_LE(std::filesystem::path(temp_path_for("/x/" + long_name + ".json"))
                  .filename()
                  .string()
                  .size(),
              255u);
    EXPECT_THROW(temp_path_for("/x/"), Error);
}

TEST(AtomicFile, CommitTempFileMovesAndFailureRemovesTemporary) {
    TempDir dir;
    const std::string target = dir / "mask.png";
    const std::string temp = temp_path_for(target);
    io_test::put_file(temp, "png bytes");
    commit_temp_file(temp, target);
    EXPECT_EQ(get_file(target), "png bytes");
    EXPECT_FALSE(std::filesystem::exists(temp));

    const std::string bad_target = dir / "missing/mask.png";
    const std::string temp2 = temp_path_for(dir / "x.png");
    io_test::put_file(temp2, "y");
    EXPECT_THROW(commit_temp_file(temp2, bad_target), Error);
    EXPECT_FALSE(std::filesystem::exists(temp2));
}

TEST(AtomicFile, ReadFile) {
    TempDir dir;
    const std::string bytes("\x89PNG\r\n\x1a\n\0\xff", 10);
    io_test::put_file(dir / "b.bin", bytes);
    EXPECT_EQ(read_file(dir / "b.bin"), bytes);
    EXPECT_EQ(read_file((io_test::put_file(dir / "empty", ""), dir / "empty")), "");

    try {
        read_file(dir / "missing.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "missing.json");
        EXPECT_EQ(e.reason(), "cannot read: No such file or directory");
    }
    try {
        read_file(dir.path());
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.reason(), "cannot read: is a folder, expected a file");
    }
}

}  // namespace
}  // namespace ov9d
