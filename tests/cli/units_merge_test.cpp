// Work units and `ov9d merge`: a job cut into units, each rendered apart into its own folder
// (as Slurm array tasks would), merges into exactly the bytes of the same job run in one
// process; merge refuses units that do not belong together or are not finished, naming why;
// `ov9d plan` cuts balanced units and lists the unfinished ones.
#include <gtest/gtest.h>

#include <filesystem>

#include "file_tree.h"
#include "ov9d/io/bop_json.h"
#include "process_kill.h"
#include "run_cli.h"

namespace fs = std::filesystem;

namespace ov9d::test {
namespace {

const std::string kObjects = std::string(OV9D_SOURCE_DIR) + "/examples/objects";
const std::string kAnnotations = std::string(OV9D_SOURCE_DIR) + "/annotations";
constexpr const char* kSingleRecipe =
    R"({"views": 5, "camera": {"width": 64, "height": 48}, "spp": 2, "rgb": "png", "seed": 5})";
constexpr const char* kMultiRecipe =
    R"({"scenes": 3, "images_per_folder": 4, "captures": {"count": 2}, )"
    R"("camera": {"preset": "ycbv", "width": 128, "height": 96}, "spp": 2})";

// `ov9d render single|multi` of the example objects with `recipe` into `out`.
std::vector<std::string> render_args(const char* command, const std::string& recipe,
                                     const std::string& out,
                                     const std::vector<std::string>& extra) {
    std::vector<std::string> a = {"render",   command, "--objects",     kObjects,
                                  "--recipe", recipe,  "--annotations", kAnnotations,
                                  "--out",    out,     "--jobs",        "2"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

std::vector<std::string> single_args(const std::string& recipe, const std::string& out,
                                     const std::vector<std::string>& extra = {}) {
    return render_args("single", recipe, out, extra);
}

std::vector<std::string> multi_args(const std::string& recipe, const std::string& out,
                                    const std::vector<std::string>& extra = {}) {
    return render_args("multi", recipe, out, extra);
}

void expect_ok(const CliResult& r, const std::string& what) {
    ASSERT_EQ(r.exit_code, 0) << what << "\n" << r.err;
}

TEST(Units, SingleObjectUnitsMergeToTheBytesOfOneProcess) {
    const std::string dir = make_temp_dir("units_single");
    write_text(dir + "/r.json", kSingleRecipe);
    expect_ok(run_ov9d_argv(single_args(dir + "/r.json", dir + "/one")), "one process");
    // 4 objects × 5 views = 20 frames in 3 units of 6, 7 and 7: objects split between units.
    std::vector<std::string> merge = {"merge"};
    for (int i = 2; i >= 0; --i) {  // any order
        const std::string out = dir + "/unit_" + std::to_string(i);
        expect_ok(
            run_ov9d_argv(single_args(dir + "/r.json", out, {"--unit", std::to_string(i) + "/3"})),
            "unit " + std::to_string(i));
        merge.push_back(out);
    }
    merge.insert(merge.end(), {"--out", dir + "/merged"});
    const CliResult m = run_ov9d_argv(merge);
    expect_ok(m, "merge");
    EXPECT_NE(m.out.find("merge: 3 units, 20 frames, 4 scenes, 4 objects"), std::string::npos)
        << m.out;
    const Tree one = read_tree(dir + "/one"), merged = read_tree(dir + "/merged");
    EXPECT_EQ(one.size(), merged.size());
    for (const auto& [path, bytes] : one) {
        ASSERT_TRUE(merged.count(path)) << path << " missing from the merged dataset";
        EXPECT_TRUE(merged.at(path) == bytes) << path << " differs";
    }
    expect_ok(run_ov9d_argv({"check", dir + "/merged"}), "check");

    // A unit run again (after a crash, or twice by a scheduler) changes nothing.
    const Tree unit1 = read_tree(dir + "/unit_1");
    expect_ok(run_ov9d_argv(single_args(dir + "/r.json", dir + "/unit_1", {"--unit", "1/3"})),
              "unit 1 again");
    EXPECT_TRUE(read_tree(dir + "/unit_1") == unit1);
}

TEST(Units, MultiObjectUnitsMergeToTheBytesOfOneProcess) {
    const std::string dir = make_temp_dir("units_multi");
    write_text(dir + "/r.json", kMultiRecipe);
    expect_ok(run_ov9d_argv(multi_args(dir + "/r.json", dir + "/one")), "one process");
    // Scenes [0, 1) and [1, 3): BOP folder 000000 holds scenes 0 and 1, so both units write it.
    for (int i = 0; i < 2; ++i)
        expect_ok(run_ov9d_argv(multi_args(dir + "/r.json", dir + "/u" + std::to_string(i),
                                           {"--unit", std::to_string(i) + "/2"})),
                  "unit");
    expect_ok(run_ov9d_argv({"merge", dir + "/u0", dir + "/u1", "--out", dir + "/merged"}),
              "merge");
    EXPECT_TRUE(read_tree(dir + "/merged") == read_tree(dir + "/one"));
}

// `ov9d shard --units` reads the units in place; its shards are those of the merged dataset,
// byte for byte, also when a BOP scene folder is split between units (multi: folder 000000
// holds scenes 0 and 1, which two units render).
TEST(Units, ShardsOfTheUnitsInPlaceAreThoseOfTheMergedDataset) {
    const std::string dir = make_temp_dir("units_shard");
    write_text(dir + "/single.json", kSingleRecipe);
    write_text(dir + "/multi.json", kMultiRecipe);
    std::vector<std::string> single_units, multi_units;
    for (int i = 0; i < 3; ++i) {
        single_units.push_back(dir + "/s" + std::to_string(i));
        expect_ok(run_ov9d_argv(single_args(dir + "/single.json", single_units.back(),
                                            {"--unit", std::to_string(i) + "/3"})),
                  "single unit");
    }
    for (int i = 0; i < 2; ++i) {
        multi_units.push_back(dir + "/m" + std::to_string(i));
        expect_ok(run_ov9d_argv(multi_args(dir + "/multi.json", multi_units.back(),
                                           {"--unit", std::to_string(i) + "/2"})),
                  "multi unit");
    }
    const auto shard = [&](const std::vector<std::string>& source, const std::string& out,
                           const std::vector<std::string>& extra) {
        std::vector<std::string> a = {"shard"};
        a.insert(a.end(), source.begin(), source.end());
        a.insert(a.end(), {"--out", out, "--max-count", "7", "--jobs", "2"});
        a.insert(a.end(), extra.begin(), extra.end());
        return run_ov9d_argv(a);
    };
    const auto units_arg = [](const std::vector<std::string>& units) {
        std::vector<std::string> a = {"--units"};
        a.insert(a.end(), units.rbegin(), units.rend());  // any order
        return a;
    };
    struct Case {
        std::vector<std::string> units;
        std::vector<std::string> extra;
        int shards;
    };
    const std::vector<Case> cases = {
        {single_units, {"--shuffle-seed", "3"}, 3},  // 20 images in shards of 7
        {multi_units, {"--samples", "instance", "--min-box", "10"}, 0},
    };
    for (size_t c = 0; c < cases.size(); ++c) {
        const std::string name = std::to_string(c);
        std::vector<std::string> merge = {"merge"};
        merge.insert(merge.end(), cases[c].units.begin(), cases[c].units.end());
        merge.insert(merge.end(), {"--out", dir + "/merged" + name});
        expect_ok(run_ov9d_argv(merge), "merge");
        expect_ok(shard({"--dataset", dir + "/merged" + name}, dir + "/from_merged" + name,
                        cases[c].extra),
                  "shard the merged dataset");
        const CliResult in_place =
            shard(units_arg(cases[c].units), dir + "/from_units" + name, cases[c].extra);
        expect_ok(in_place, "shard the units");
        const Tree expected = read_tree(dir + "/from_merged" + name);
        if (cases[c].shards > 0) {
            EXPECT_TRUE(expected.count("shard-000002.tar")) << name;
        }
        EXPECT_GE(expected.size(), 3u) << "no shards written";
        EXPECT_TRUE(read_tree(dir + "/from_units" + name) == expected)
            << "case " << name << ": the units' shards differ from the merged dataset's";
        expect_ok(run_ov9d_argv({"check", dir + "/from_units" + name}), "check the shards");
    }

    // Units that do not make one finished job are refused as merge refuses them.
    const CliResult missing =
        shard({"--units", single_units[0], single_units[2]}, dir + "/refused", {});
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_EQ(missing.err, "error: units 1 of 3 are not among the folders given\n");
    const CliResult both =
        shard({"--dataset", dir + "/merged0", "--units", single_units[0]}, dir + "/refused", {});
    EXPECT_EQ(both.exit_code, 1);
    EXPECT_NE(both.err.find("--dataset DIR, or the work units of one job: --units"),
              std::string::npos)
        << both.err;
    EXPECT_FALSE(fs::exists(dir + "/refused"));
}

TEST(Units, MergeRefusesUnitsThatDoNotMakeOneJob) {
    const std::string dir = make_temp_dir("units_refuse");
    write_text(dir + "/r.json", kSingleRecipe);
    for (int i = 0; i < 2; ++i)
        expect_ok(run_ov9d_argv(single_args(
                      dir + "/r.json", dir + "/u" + std::to_string(i),
                      {"--unit", std::to_string(i) + "/2", "--only", "can_001,duck_001"})),
                  "unit");
    const auto merge_err = [&](const std::vector<std::string>& units) {
        std::vector<std::string> a = {"merge"};
        a.insert(a.end(), units.begin(), units.end());
        a.insert(a.end(), {"--out", dir + "/merged"});
        const CliResult r = run_ov9d_argv(a);
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_FALSE(fs::exists(dir + "/merged")) << "a refused merge wrote something";
        return r.err;
    };
    EXPECT_EQ(merge_err({dir + "/u0"}), "error: units 1 of 2 are not among the folders given\n");
    EXPECT_EQ(merge_err({dir + "/u0", dir + "/u0"}),
              "error: " + dir + "/u0: is unit 0/2, as is " + dir + "/u0\n");
    // Another seed: the recipe differs.
    expect_ok(
        run_ov9d_argv(single_args(dir + "/r.json", dir + "/s1",
                                  {"--unit", "1/2", "--only", "can_001,duck_001", "--seed", "9"})),
        "other seed");
    EXPECT_EQ(merge_err({dir + "/u0", dir + "/s1"}), "error: " + dir +
                                                         "/s1: was made with other settings than " +
                                                         dir + "/u0 (recipe.seed differs)\n");
    // A frame lost (its record gone): the unit is not finished.
    fs::remove_all(dir + "/u1/.ov9d/frames/train/duck_001_000/000004.json");
    EXPECT_EQ(merge_err({dir + "/u0", dir + "/u1"}),
              "error: " + dir +
                  "/u1: unit 1/2: 1 of its 5 frames are not rendered (first: "
                  "train/duck_001_000/4); run the unit again, then merge\n");
    EXPECT_NE(merge_err({dir + "/nowhere"}).find("is not a unit folder"), std::string::npos);
}

TEST(Units, PlanCutsBalancedUnitsAndListsTheUnfinished) {
    const std::string dir = make_temp_dir("units_plan");
    write_text(dir + "/r.json", kSingleRecipe);
    const std::vector<std::string> plan = {"plan",     "single",        "--objects", kObjects,
                                           "--recipe", dir + "/r.json", "--units",   "3"};
    const CliResult r = run_ov9d_argv(plan);
    expect_ok(r, "plan");
    const Json json = parse_json(r.out, "plan");
    EXPECT_EQ(json["total_frames"], 20);
    ASSERT_EQ(json["units"].size(), 3u);
    EXPECT_EQ(json["units"][0]["frames"], 6);
    EXPECT_EQ(json["units"][1]["frames"], 7);
    EXPECT_EQ(json["units"][2]["frames"], 7);
    // Unit 0: bottle_001 views 0-4 and can_001 view 0.
    EXPECT_EQ(json["units"][0]["work"][1]["object"], "can_001");
    EXPECT_EQ(json["units"][0]["work"][1]["views"], Json::array({0, 1}));

    std::vector<std::string> incomplete = plan;
    incomplete.insert(incomplete.end(), {"--unit-dirs", dir + "/unit_{i}", "--incomplete"});
    EXPECT_EQ(run_ov9d_argv(incomplete).out, "0,1,2\n");
    expect_ok(run_ov9d_argv(single_args(dir + "/r.json", dir + "/unit_1", {"--unit", "1/3"})),
              "unit 1");
    EXPECT_EQ(run_ov9d_argv(incomplete).out, "0,2\n");
}

}  // namespace
}  // namespace ov9d::test
