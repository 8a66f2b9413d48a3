// The tar writer: fixed metadata, exact sizes, the same bytes twice, nothing left on failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../cli/file_tree.h"
#include "../common/error_text.h"
#include "../common/temp_dir.h"
#include "ov9d/shard/tar_shard_reader.h"
#include "ov9d/shard/tar_shard_writer.h"

namespace fs = std::filesystem;

namespace ov9d {
namespace {

void write_two_members(const std::string& path) {
    TarShardWriter w(path);
    w.add("a_000000.rgb.png", std::string(700, 'x'));
    w.add("a_000000.gt.json", "[]");
    EXPECT_EQ(w.members(), 2);
    EXPECT_EQ(w.size(), tar_member_bytes(700) + tar_member_bytes(2) + kTarEndBytes);
    w.finish();
}

TEST(TarShardWriter, SizesAreExactAndMetadataFixed) {
    test::TempDir dir;
    const std::string path = dir / "shard-000000.tar";
    write_two_members(path);
    EXPECT_EQ(fs::file_size(path), (512 + 1024) + (512 + 512) + 1024u);
    std::vector<TarMember> members;
    read_tar_members(path, true, [&](const TarMember& m) { members.push_back(m); });
    ASSERT_EQ(members.size(), 2u);
    EXPECT_EQ(members[0].name, "a_000000.rgb.png");
    EXPECT_EQ(members[0].bytes, std::string(700, 'x'));
    EXPECT_EQ(members[1].bytes, "[]");
    for (const TarMember& m : members) {
        EXPECT_TRUE(m.regular_file);
        EXPECT_EQ(m.mode, 0444);
        EXPECT_EQ(m.mtime, 0);
        EXPECT_EQ(m.uid, 0);
        EXPECT_EQ(m.gid, 0);
    }
}

TEST(TarShardWriter, SameMembersGiveTheSameBytes) {
    test::TempDir dir;
    write_two_members(dir / "one.tar");
    write_two_members(dir / "two.tar");
    EXPECT_EQ(test::read_bytes(dir / "one.tar"), test::read_bytes(dir / "two.tar"));
}

TEST(TarShardWriter, UnfinishedLeavesNothingAndLongNamesAreRefused) {
    test::TempDir dir;
    const std::string path = dir / "shard-000000.tar";
    {
        TarShardWriter w(path);
        w.add("k.rgb.png", "abc");
        EXPECT_EQ(test::error_of([&] { w.add(std::string(101, 'k') + ".x", "abc"); }),
                  path + ": member name \"" + std::string(101, 'k') +
                      ".x\" is 103 bytes; a ustar name holds 1 to 100");
    }
    EXPECT_TRUE(fs::is_empty(dir.path()));  // neither the shard nor its temporary
    EXPECT_FALSE(fs::exists(path));
}

TEST(TarShardWriter, TemporaryIsHiddenUntilFinished) {
    test::TempDir dir;
    const std::string path = dir / "shard-000003.tar";
    TarShardWriter w(path);
    w.add("k.depth.png", "abc");
    ASSERT_FALSE(fs::exists(path));
    int temporaries = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) {
        EXPECT_TRUE(is_tar_shard_temp_name(e.path().filename().string()));
        ++temporaries;
    }
    EXPECT_EQ(temporaries, 1);
    w.finish();
    EXPECT_TRUE(fs::exists(path));
    EXPECT_FALSE(is_tar_shard_temp_name("shard-000003.tar"));
}

TEST(TarShardReader, RefusesWhatIsNoTarAndCutShards) {
    test::TempDir dir;
    const std::string junk = dir.write("shard-000000.tar", "this is not a tar archive at all");
    EXPECT_NE(test::error_of([&] {
                  read_tar_members(junk, false, [](const TarMember&) {});
              }).find(junk + ": "),
              std::string::npos);
    const std::string whole = dir / "whole.tar";
    write_two_members(whole);
    const std::string bytes = test::read_bytes(whole);
    const std::string cut = dir.write("cut.tar", bytes.substr(0, 900));  // inside member 1
    const std::string message =
        test::error_of([&] { read_tar_members(cut, true, [](const TarMember&) {}); });
    EXPECT_NE(message.find("cut.tar: "), std::string::npos) << message;
    EXPECT_NE(message.find("a_000000.rgb.png"), std::string::npos) << message;
}

}  // namespace
}  // namespace ov9d
