// Same commands, same seeds, same bytes: the demo's objects rendered by `render single` (the
// demo's recipe, smaller) and a `render frame` of fuze.obj must give exactly the files whose
// digests tests/data/golden/*.sha256 hold. A restructuring must leave them unchanged; a change
// of bytes on purpose regenerates them (tests/data/golden/make_golden.sh says how).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "../cli/run_cli.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;
const std::string kGolden = std::string(OV9D_SOURCE_DIR) + "/tests/data/golden";

// path → digest, from `sha256sum` lines.
std::map<std::string, std::string> read_digests(const std::string& file) {
    std::map<std::string, std::string> digests;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line))
        if (line.size() > 66) digests[line.substr(66)] = line.substr(0, 64);
    return digests;
}

void expect_same_files(const std::string& want_file, const std::string& got_file) {
    const auto want = read_digests(want_file), got = read_digests(got_file);
    ASSERT_FALSE(want.empty()) << want_file;
    for (const auto& [path, digest] : want) {
        const auto it = got.find(path);
        if (it == got.end())
            ADD_FAILURE() << path << " is missing";
        else
            EXPECT_EQ(it->second, digest) << path << " has other bytes";
    }
    for (const auto& [path, digest] : got) EXPECT_TRUE(want.count(path)) << path << " is new";
}

TEST(GoldenDatasets, SameCommandsGiveTheRecordedBytes) {
    const std::string out = make_temp_dir("golden");
    const std::string cmd =
        "'" + kGolden + "/make_golden.sh' '" + OV9D_CLI + "' '" + out + "' >'" + out + "/log' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    expect_same_files(kGolden + "/render_single.sha256", out + "/render_single.sha256");
    expect_same_files(kGolden + "/render_frame.sha256", out + "/render_frame.sha256");
    fs::remove_all(out);
}

}  // namespace
}  // namespace ov9d::test
