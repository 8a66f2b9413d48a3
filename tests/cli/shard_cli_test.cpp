// `ov9d shard` as a user runs it: killed with SIGKILL at random moments and rerun, it ends with
// the bytes of an uninterrupted run, and no shard file is ever partial; a full disk is one error
// line and leaves no shard that looks finished.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "../shard/shard_fixture.h"
#include "file_tree.h"
#include "killed_runs.h"
#include "ov9d/core/rng.h"
#include "ov9d/shard/tar_shard_reader.h"
#include "process_kill.h"

namespace fs = std::filesystem;

namespace ov9d::test {
namespace {

std::vector<std::string> shard_args(const std::string& out) {
    // Instance crops of the multi-object scenes (decoded, cropped, encoded): slow enough to be
    // killed amid a shard; one sample a shard, so many shards finish along the way.
    return {
        "shard",       "--dataset", multi_dataset(),  "--out", out,      "--samples", "instance",
        "--max-count", "2",         "--shuffle-seed", "4",     "--jobs", "2"};
}

// Every shard file present is whole and equals the uninterrupted run's file of that name.
void expect_shards_match_reference(const std::string& out, const Tree& reference,
                                   const std::string& when) {
    for (const std::string& name : shard_files(out)) {
        const std::string path = out + "/" + name;
        ASSERT_TRUE(reference.count(name)) << when << ": " << name << " is not in the reference";
        EXPECT_TRUE(read_bytes(path) == reference.at(name)) << when << ": " << name << " differs";
    }
}

TEST(ShardCli, KilledAtRandomMomentsThenRerunGivesTheSameShards) {
    const std::string dir = make_temp_dir("shard_kill");
    const std::string ref = dir + "/ref";
    const CliResult r = run_ov9d_argv(shard_args(ref));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Tree reference = read_tree(ref);
    ASSERT_GT(shard_files(ref).size(), 5u);

    const std::string out = dir + "/out";
    Rng rng(2026);
    int mid_run_kills = 0;
    const size_t total = shard_files(ref).size();
    for (int round = 0; round < 4; ++round) {
        SpawnOptions options;
        options.err_path = dir + "/err_" + std::to_string(round) + ".txt";
        const size_t before = fs::exists(out) ? shard_files(out).size() : 0;
        const pid_t pid = spawn_ov9d(shard_args(out), options);
        // Kill amid shards, not in the start-up: once this attempt has finished a shard of its
        // own, after a random further delay.
        int code = 0;
        bool ended = false;
        while (!(ended = child_exited(pid, &code)) &&
               (fs::exists(out) ? shard_files(out).size() : 0) <= before)
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        if (!ended) {
            std::this_thread::sleep_for(std::chrono::milliseconds(rng.below(40)));
            code = kill_child(pid);
        }
        const size_t finished = shard_files(out).size();
        if (code == 128 + SIGKILL && finished < total) {
            ++mid_run_kills;
            EXPECT_FALSE(fs::exists(out + "/key_to_shard.json"))
                << "key_to_shard.json before the last shard";
        }
        expect_shards_match_reference(out, reference, "after kill " + std::to_string(round));
        if (finished == total) break;
    }
    EXPECT_GT(mid_run_kills, 0) << "no kill landed between shards; the test proved nothing";
    const CliResult last = run_ov9d_argv(shard_args(out));
    ASSERT_EQ(last.exit_code, 0) << last.err;
    EXPECT_TRUE(temporaries(out).empty());
    EXPECT_TRUE(read_tree(out) == reference);
}

TEST(ShardCli, AFullDiskIsOneErrorLineAndLeavesNoShardThatLooksFinished) {
    const std::string dir = make_temp_dir("shard_full");
    const std::string ref = dir + "/ref";
    ASSERT_EQ(run_ov9d_argv(shard_args(ref)).exit_code, 0);
    const Tree reference = read_tree(ref);

    const std::string out = dir + "/out";
    // Files above 600 kB cannot be written: the first shards fit, a later one does not.
    const CliResult full = run_ov9d_argv(shard_args(out), 600000);
    EXPECT_NE(full.exit_code, 0);
    EXPECT_NE(full.err.find("error: " + out + "/shard-0000"), std::string::npos) << full.err;
    EXPECT_TRUE(temporaries(out).empty()) << "a failed shard's temporary stayed behind";
    expect_shards_match_reference(out, reference, "after the full disk");
    EXPECT_LT(shard_files(out).size(), shard_files(ref).size());
    EXPECT_FALSE(fs::exists(out + "/key_to_shard.json"));

    const CliResult rerun = run_ov9d_argv(shard_args(out));
    ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
    EXPECT_TRUE(read_tree(out) == reference);
}

TEST(ShardCli, HelpShowsExamplesAndBadOptionsAreOneLine) {
    const CliResult help = run_ov9d_argv({"shard", "--help"});
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("Examples:"), std::string::npos);
    EXPECT_NE(help.out.find("ov9d shard --dataset"), std::string::npos);
    const CliResult bad = run_ov9d_argv(
        {"shard", "--dataset", "/nonexistent/ds", "--out", make_temp_dir("shard_bad") + "/s"});
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_EQ(bad.err, "error: /nonexistent/ds: does not exist\n");
    const CliResult kind = run_ov9d_argv({"shard", "--dataset", multi_dataset(), "--out",
                                          make_temp_dir("shard_bad") + "/s", "--samples", "crop"});
    EXPECT_NE(kind.exit_code, 0);
    EXPECT_NE(kind.err.find("--samples"), std::string::npos) << kind.err;
}

}  // namespace
}  // namespace ov9d::test
