// `ov9d check SHARDS_DIR` as a user runs it, on the shards `ov9d shard` makes of the check tests'
// hand-built dataset: good shards pass with the shard summary line; a truncated shard fails
// with the line that names it, in text and in --json.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "check/tiny_dataset.h"
#include "common/temp_dir.h"
#include "ov9d/io/bop_json.h"
#include "run_cli.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

// Three one-image scenes in shards of two samples: shard-000000.tar and shard-000001.tar.
std::string write_shards(const TempDir& dir) {
    const std::string dataset = dir / "dataset", shards = dir / "shards";
    for (const char* scene : {"000000", "000001", "000002"})
        check_test::write_tiny_scene(dataset, scene);
    const CliResult r = run_ov9d("shard --dataset " + quoted(dataset) + " --out " + quoted(shards) +
                                 " --max-count 2");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    return shards;
}

TEST(ShardCheckCli, GoodShardsPass) {
    TempDir dir;
    const std::string shards = write_shards(dir);
    const CliResult r = run_ov9d("check " + quoted(shards));
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(r.out, "checked 2 shards, 3 samples, 27 members: 0 errors, 0 warnings\n");
}

TEST(ShardCheckCli, TruncatedShardFailsWithALineNamingIt) {
    TempDir dir;
    const std::string shards = write_shards(dir);
    const std::string shard = shards + "/shard-000001.tar";
    fs::resize_file(shard, 520);  // inside the first member's data

    const CliResult r = run_ov9d("check " + quoted(shards));
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_EQ(r.out.rfind("error: " + shard + ": cannot be read to its end: ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("truncated member"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nchecked 2 shards, 2 samples, "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(": 1 error, 0 warnings\n"), std::string::npos) << r.out;

    const CliResult j = run_ov9d("check --json " + quoted(shards));
    EXPECT_EQ(j.exit_code, 1) << j.err;
    const Json report = parse_json(j.out, "check --json");
    EXPECT_FALSE(report["ok"].get<bool>());
    EXPECT_EQ(report["shards"], 2);
    ASSERT_EQ(report["findings"].size(), 1u) << j.out;
    EXPECT_EQ(report["findings"][0]["check"], "tar");
    EXPECT_EQ(report["findings"][0]["file"], shard);
}

TEST(ShardCheckCli, HelpMentionsShardFolders) {
    const CliResult r = run_ov9d("check --help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("ov9d check /tmp/shards"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("shard-*.tar"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace ov9d::test
