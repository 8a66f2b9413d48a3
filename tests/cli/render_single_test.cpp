// `ov9d render single` end to end: many views of every object of a set, deterministic whatever
// the thread count, one view alone equal to the same view of a full run, resumable after SIGKILL
// at any moment and after a full disk, and refusing bad recipes, broken meshes (with --strict)
// and folders another recipe made, with one `error: <file>: <what>` line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "file_tree.h"
#include "killed_runs.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"
#include "process_kill.h"
#include "run_cli.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;

const std::string kObjects = std::string(OV9D_SOURCE_DIR) + "/examples/objects";
const std::string kManifest = kObjects + "/objectset.json";
const std::string kAnnotations = std::string(OV9D_SOURCE_DIR) + "/annotations";
const std::vector<std::string> kNames = {"bottle_001", "can_001", "duck_001", "teapot_001"};

// 4 views of 64×48 at 4 spp: about a second for the four example objects.
const char* const kTinyRecipe =
    R"({"views": 4, "camera": {"width": 64, "height": 48}, "spp": 4, "rgb": "png", "seed": 5})";
// A few seconds of rendering on one thread, so that kills land amid the frames.
const char* const kKillRecipe =
    R"({"views": 8, "camera": {"width": 128, "height": 96}, "spp": 64, "rgb": "png", "seed": 7})";
// Large, noisy NOCS and RGB PNGs (tens of kB, varying from view to view): some exceed a file
// size limit that the model's PLY and the earlier views stay under.
const char* const kFullDiskRecipe =
    R"({"views": 6, "camera": {"width": 320, "height": 240}, "spp": 1, "rgb": "png", "seed": 3})";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::string im_name(int im_id) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d", im_id);
    return name;
}

// The first stderr line that is an error (the CLI prints exactly one), or "".
std::string error_line(const std::string& err) {
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("error: ", 0) == 0) return line;
    return "";
}

// A temp folder removed at the end of the test, with the recipes written into it.
class Workspace {
  public:
    explicit Workspace(const std::string& tag) : dir_(make_temp_dir(tag)) {}
    ~Workspace() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    std::string path(const std::string& rel) const { return dir_ + "/" + rel; }
    std::string recipe(const std::string& name, const std::string& json) const {
        write_text(path(name), json);
        return path(name);
    }

  private:
    std::string dir_;
};

std::vector<std::string> single_args(const std::string& recipe, const std::string& out,
                                     const std::vector<std::string>& extra = {},
                                     const std::string& objects = kObjects) {
    std::vector<std::string> args = {"render",   "single", "--objects", objects,
                                     "--recipe", recipe,   "--out",     out};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

// Same structure, numbers within `tol`.
bool json_near(const Json& a, const Json& b, double tol) {
    if (a.is_number() && b.is_number()) return std::abs(a.get<double>() - b.get<double>()) <= tol;
    if (a.type() != b.type()) return false;
    if (a.is_array()) {
        if (a.size() != b.size()) return false;
        for (size_t i = 0; i < a.size(); ++i)
            if (!json_near(a[i], b[i], tol)) return false;
        return true;
    }
    if (a.is_object()) {
        if (a.size() != b.size()) return false;
        for (const auto& item : a.items())
            if (!b.contains(item.key()) || !json_near(item.value(), b[item.key()], tol))
                return false;
        return true;
    }
    return a == b;
}

// Python's '_'.join(folder.split('_')[:-2]): OO3D-9D's loader takes the category from the scene
// folder's name this way.
std::string oo3d9d_category_of_folder(const std::string& folder) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(folder);
    while (std::getline(in, part, '_')) parts.push_back(part);
    if (!folder.empty() && folder.back() == '_') parts.push_back("");
    std::string joined;
    for (size_t i = 0; i + 2 < parts.size(); ++i) joined += (i ? "_" : "") + parts[i];
    return joined;
}

// ---------------------------------------------------------------------------------------------

TEST(RenderSingle, SameBytesWhateverTheThreadCountAndTheSeedChangesThem) {
    Workspace ws("rs_determinism");
    const std::string recipe = ws.recipe("tiny.json", kTinyRecipe);
    const std::string one = ws.path("jobs1"), two = ws.path("jobs2"), other = ws.path("seed6");
    const CliResult r1 = run_ov9d_argv(single_args(recipe, one, {"--jobs", "1"}));
    ASSERT_EQ(r1.exit_code, 0) << r1.err;
    const CliResult r2 = run_ov9d_argv(single_args(recipe, two, {"--jobs", "2"}));
    ASSERT_EQ(r2.exit_code, 0) << r2.err;
    EXPECT_TRUE(contains(r1.out, "16 frames (16 rendered, 0 already done)")) << r1.out;

    const Tree a = read_tree(one), b = read_tree(two);
    int rgb = 0, records = 0;
    for (const auto& [path, bytes] : a) {
        rgb += path.find("/rgb/") != std::string::npos;
        records += path.rfind(".ov9d/frames/", 0) == 0;
    }
    EXPECT_EQ(rgb, 16);
    EXPECT_EQ(records, 16);
    EXPECT_TRUE(a.count(".ov9d/run.json"));
    EXPECT_TRUE(a.count("contact_sheet.png"));
    EXPECT_EQ(tree_differences(a, b), "");  // file lists and bytes, .ov9d included

    // Another seed: other cameras, lights and samples.
    const CliResult r3 =
        run_ov9d_argv(single_args(recipe, other, {"--seed", "6", "--only", "can_001"}));
    ASSERT_EQ(r3.exit_code, 0) << r3.err;
    const Tree c = read_tree(other);
    for (int im = 0; im < 4; ++im) {
        const std::string path = "train/can_001_000/rgb/" + im_name(im) + ".png";
        ASSERT_TRUE(a.count(path) && c.count(path)) << path;
        EXPECT_NE(a.at(path), c.at(path)) << path;
    }
    Json gt_a = read_json(one + "/train/can_001_000/scene_gt.json");
    Json gt_c = read_json(other + "/train/can_001_000/scene_gt.json");
    ASSERT_EQ(gt_a.size(), 4u);
    ASSERT_EQ(gt_c.size(), 4u);
    for (int im = 0; im < 4; ++im) {
        const std::string k = std::to_string(im);
        EXPECT_EQ(gt_a[k][0]["obj_id"], 2);
        EXPECT_EQ(gt_c[k][0]["obj_id"], 2);
        EXPECT_NE(gt_a[k][0]["cam_R_m2c"], gt_c[k][0]["cam_R_m2c"]) << "im " << im;
        EXPECT_NE(gt_a[k][0]["cam_t_m2c"], gt_c[k][0]["cam_t_m2c"]) << "im " << im;
    }
}

TEST(RenderSingle, OneViewAloneEqualsThatViewOfTheFullRun) {
    Workspace ws("rs_one_view");
    const std::string recipe = ws.recipe("tiny.json", kTinyRecipe);
    const std::string full = ws.path("full"), alone = ws.path("alone");
    const CliResult rf = run_ov9d_argv(single_args(recipe, full));
    ASSERT_EQ(rf.exit_code, 0) << rf.err;
    const CliResult ra =
        run_ov9d_argv(single_args(recipe, alone, {"--only", "can_001", "--view-range", "2:3"}));
    ASSERT_EQ(ra.exit_code, 0) << ra.err;
    EXPECT_TRUE(contains(ra.out, "1 frames (1 rendered, 0 already done)")) << ra.out;

    const std::string scene = "/train/can_001_000/";
    // Exactly the one view's images, byte for byte those of the full run.
    std::vector<std::string> images;
    for (const auto& e : fs::recursive_directory_iterator(alone + scene))
        if (e.is_regular_file() && e.path().extension() == ".png")
            images.push_back(fs::relative(e.path(), alone + scene).generic_string());
    std::sort(images.begin(), images.end());
    const std::vector<std::string> want = {"depth/000002.png", "mask/000002_000000.png",
                                           "mask_visib/000002_000000.png", "nocs/000002.png",
                                           "rgb/000002.png"};
    EXPECT_EQ(images, want);
    for (const std::string& rel : want)
        EXPECT_EQ(slurp(alone + scene + rel), slurp(full + scene + rel)) << rel;
    // No other object's scene; obj id 2 (the set's order) even though only can_001 was picked.
    std::vector<std::string> scenes;
    for (const auto& e : fs::directory_iterator(alone + "/train"))
        scenes.push_back(e.path().filename().string());
    EXPECT_EQ(scenes, std::vector<std::string>{"can_001_000"});
    EXPECT_EQ(slurp(alone + "/models/obj_000002.ply"), slurp(full + "/models/obj_000002.ply"));

    for (const char* file :
         {"scene_gt.json", "scene_camera.json", "scene_gt_info.json", "scene_meta.json"}) {
        Json a = read_json(alone + scene + file), f = read_json(full + scene + file);
        ASSERT_EQ(a.size(), 1u) << file << ": " << a.dump();
        ASSERT_TRUE(a.contains("2")) << file;
        ASSERT_EQ(f.size(), 4u) << file;
        EXPECT_EQ(a["2"], f["2"]) << file;
    }
}

// Kills ov9d (its own PID, not a shell's) at random moments, runs the same command again until
// it finishes, and compares with an uninterrupted run. The killed runs use one thread (a longer
// rendering phase to land in), the uninterrupted one all cores: the bytes are the same.
// With adaptive sampling each pixel's sample count depends on its own samples and its
// neighbours', in passes: still the same bytes on one thread and on two, and the recipe kept in
// run.json says so. The RGB differs from the fixed-spp run's (fewer samples where it is flat).
TEST(RenderSingle, AdaptiveSamplingGivesTheSameBytesWhateverTheThreadCount) {
    Workspace ws("rs_adaptive");
    const std::string recipe =
        ws.recipe("adaptive.json", R"({"views": 4, "camera": {"width": 64, "height": 48}, "spp": 64,
            "rgb": "png", "seed": 5,
            "adaptive_sampling": {"noise_threshold": 0.2, "min_spp": 4}})");
    const std::string fixed_recipe = ws.recipe(
        "fixed.json",
        R"({"views": 4, "camera": {"width": 64, "height": 48}, "spp": 64, "rgb": "png", "seed": 5})");
    const std::string one = ws.path("jobs1"), two = ws.path("jobs2"), fixed = ws.path("fixed");
    for (const auto& [r, out, jobs] : {std::tuple{recipe, one, "1"}, std::tuple{recipe, two, "2"},
                                       std::tuple{fixed_recipe, fixed, "2"}}) {
        const CliResult run =
            run_ov9d_argv(single_args(r, out, {"--jobs", jobs, "--only", "can_001"}));
        ASSERT_EQ(run.exit_code, 0) << run.err;
    }
    const Tree a = read_tree(one), b = read_tree(two), c = read_tree(fixed);
    EXPECT_EQ(tree_differences(a, b), "");
    const Json run = read_json(one + "/.ov9d/run.json");
    EXPECT_NE(run.dump().find("\"adaptive_sampling\":{\"min_spp\":4,\"noise_threshold\":0.2}"),
              std::string::npos)
        << run.dump();
    int differing = 0;
    for (int im = 0; im < 4; ++im) {
        const std::string path = "train/can_001_000/rgb/" + im_name(im) + ".png";
        ASSERT_TRUE(a.count(path) && c.count(path)) << path;
        differing += a.at(path) != c.at(path);
    }
    EXPECT_EQ(differing, 4);
}

TEST(RenderSingle, KilledAtRandomMomentsAndRunAgainGivesTheSameBytes) {
    Workspace ws("rs_kill");
    const std::string recipe = ws.recipe("kill.json", kKillRecipe);
    const std::string ref = ws.path("ref"), out = ws.path("killed");
    const CliResult rr = run_ov9d_argv(single_args(recipe, ref));
    ASSERT_EQ(rr.exit_code, 0) << rr.err;
    const Tree want = read_tree(ref);
    const int total = int(frame_records(ref).size());
    ASSERT_EQ(total, 32);

    KillPlan plan;
    plan.args = single_args(recipe, out, {"--jobs", "1"});
    plan.out = out;
    plan.total_frames = total;
    plan.width = 128;
    plan.height = 96;
    plan.log_dir = ws.path("");
    plan.delay_seed = 20261212;
    const KillHistory h = kill_and_rerun_until_done(plan);
    ASSERT_TRUE(h.finished) << h.log;
    EXPECT_GE(h.kills, 3) << h.log;
    EXPECT_GE(h.mid_run_kills, 1) << h.log;
    EXPECT_EQ(temporaries(out), std::vector<std::string>{}) << h.log;
    EXPECT_EQ(tree_differences(want, read_tree(out)), "") << h.log;

    // A finished run, run again, renders nothing and changes nothing.
    const CliResult again = run_ov9d_argv(single_args(recipe, out));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_TRUE(contains(again.out, "32 frames (0 rendered, 32 already done)")) << again.out;
    EXPECT_EQ(tree_differences(want, read_tree(out)), "");
    std::printf("%s", h.log.c_str());
}

// A kill between creating <out>/.ov9d and renaming run.json into place leaves the folder with
// nothing but an empty .ov9d, or one holding run.json's temporary. The same command must still
// finish the job (it is ov9d's own folder, not "a folder not made by ov9d").
TEST(RenderSingle, KilledBeforeRunJsonWasWrittenAndRunAgainFinishes) {
    Workspace ws("rs_kill_early");
    const std::string recipe = ws.recipe("tiny.json", kTinyRecipe);
    const std::string ref = ws.path("ref");
    const std::vector<std::string> only = {"--only", "can_001"};
    const CliResult rr = run_ov9d_argv(single_args(recipe, ref, only));
    ASSERT_EQ(rr.exit_code, 0) << rr.err;
    const Tree want = read_tree(ref);

    for (const bool with_temporary : {false, true}) {
        const std::string out = ws.path(with_temporary ? "temp" : "empty");
        fs::create_directories(out + "/.ov9d");
        if (with_temporary) write_text(out + "/.ov9d/.run.json.tmp.4194301.4194301.json", "{\"co");
        const CliResult r = run_ov9d_argv(single_args(recipe, out, only));
        EXPECT_EQ(r.exit_code, 0) << (with_temporary ? "with run.json's temporary: " : "empty: ")
                                  << r.err;
        EXPECT_EQ(temporaries(out), std::vector<std::string>{});
        EXPECT_EQ(tree_differences(want, read_tree(out)), "");
    }
}

TEST(RenderSingle, BadRecipesAreRefusedNamingTheFileAndTheKey) {
    Workspace ws("rs_bad_recipe");
    struct Case {
        const char* json;
        const char* key;   // named in the message
        const char* what;  // and what is wrong with it
    };
    const Case cases[] = {
        {R"({"view": 3})", "unknown key 'view'", "scenes/README.md"},
        {R"({"lights": {"cnt": 2}})", "unknown key 'lights.cnt'", "scenes/README.md"},
        {R"({"views": "ten"})", "views", "is a string, expected an integer"},
        {R"({"views": 0})", "views", "must be at least 1"},
        {R"({"distance": [0, 2]})", "distance", "must be positive"},
        {R"({"distance": [5, 3]})", "distance", "lo is above hi"},
        {R"({"spp": -1})", "spp", "must be in [1, 65536]"},
        {R"({"views": 3, "spp": )", "line 1", "invalid JSON"},
    };
    int n = 0;
    for (const Case& c : cases) {
        const std::string recipe = ws.recipe("bad_" + std::to_string(n) + ".json", c.json);
        const std::string out = ws.path("out_" + std::to_string(n++));
        const CliResult r = run_ov9d_argv(single_args(recipe, out));
        EXPECT_EQ(r.exit_code, 1) << c.json;
        const std::string line = error_line(r.err);
        EXPECT_EQ(line.rfind("error: " + recipe + ": ", 0), 0u) << c.json << "\n" << r.err;
        EXPECT_TRUE(contains(line, c.key)) << c.json << "\n" << line;
        EXPECT_TRUE(contains(line, c.what)) << c.json << "\n" << line;
        EXPECT_EQ(r.out, "") << c.json;
        EXPECT_FALSE(fs::exists(out)) << c.json << ": the refused run wrote " << out;
    }
}

TEST(RenderSingle, ABrokenMeshIsSkippedOrWithStrictStopsTheRun) {
    Workspace ws("rs_broken");
    const std::string set = ws.path("set");
    fs::create_directories(set + "/can_001");
    fs::create_directories(set + "/broken_001");
    fs::create_directories(set + "/teapot_001");
    fs::copy_file(std::string(OV9D_TEST_DATA) + "/meshes/cylinder.stl",
                  set + "/can_001/cylinder.stl");
    fs::copy_file(std::string(OV9D_TEST_DATA) + "/assimp_invalid/malformed.obj",
                  set + "/broken_001/broken.obj");
    fs::copy_file(std::string(OV9D_TEST_DATA) + "/meshes/teapot.stl",
                  set + "/teapot_001/teapot.stl");
    write_text(set + "/objectset.json", R"({"objects": [
  {"name": "can_001", "category": "can", "mesh": "can_001/cylinder.stl", "scale_to_mm": 15},
  {"name": "broken_001", "category": "broken", "mesh": "broken_001/broken.obj"},
  {"name": "teapot_001", "category": "teapot", "mesh": "teapot_001/teapot.stl", "scale_to_mm": 3}
]})");
    const std::string recipe = ws.recipe("tiny.json", kTinyRecipe);
    const std::string broken = set + "/broken_001/broken.obj";

    const std::string out = ws.path("out");
    const CliResult r = run_ov9d_argv(single_args(recipe, out, {}, set));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "skipped broken_001: " + broken)) << r.out;
    EXPECT_TRUE(contains(r.out, "2 objects, 2 scenes, 8 frames (8 rendered")) << r.out;
    EXPECT_TRUE(contains(r.err, "warning: " + broken)) << r.err;
    EXPECT_EQ(error_line(r.err), "");
    EXPECT_TRUE(fs::exists(out + "/train/can_001_000/scene_gt.json"));
    EXPECT_TRUE(fs::exists(out + "/train/teapot_001_000/scene_gt.json"));
    EXPECT_FALSE(fs::exists(out + "/train/broken_001_000"));
    Json objects = read_json(out + "/objects.json");
    EXPECT_EQ(objects.size(), 2u) << objects.dump();
    EXPECT_EQ(objects["1"]["name"], "can_001");
    EXPECT_EQ(objects["3"]["name"], "teapot_001");  // ids follow the manifest, gaps and all
    EXPECT_EQ(read_json(out + "/models/models_info.json").size(), 2u);
    EXPECT_EQ(expect_recorded_frames_whole(out, 64, 48), 8);

    if (run_ov9d_argv({"check", "--help"}).exit_code == 0) {
        const CliResult check = run_ov9d_argv({"check", out});
        EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
        EXPECT_TRUE(contains(check.out, "2 scenes, 8 images")) << check.out;
        EXPECT_TRUE(contains(check.out, " 0 errors")) << check.out;
    }

    const CliResult strict =
        run_ov9d_argv(single_args(recipe, ws.path("strict"), {"--strict"}, set));
    EXPECT_EQ(strict.exit_code, 1) << strict.out;
    EXPECT_EQ(error_line(strict.err).rfind("error: " + broken + ": ", 0), 0u) << strict.err;
    EXPECT_FALSE(contains(strict.out, "skipped")) << strict.out;
    EXPECT_FALSE(fs::exists(ws.path("strict") + "/train/teapot_001_000"));
}

// A 5 m truck in metres (glTF says so), seen from up to 5.5 diagonals: once refused because its
// depth would clamp at depth_scale 0.1, now each such frame records a larger depth_scale, and
// the dataset passes `ov9d check`, NOCS against depth included.
TEST(RenderSingle, AFarObjectGetsALargerDepthScaleInsteadOfBeingRefused) {
    Workspace ws("rs_truck");
    const std::string set = ws.path("set");
    fs::create_directories(set + "/truck_001");
    fs::copy_file(std::string(OV9D_TEST_DATA) + "/meshes/CesiumMilkTruck.glb",
                  set + "/truck_001/truck.glb");
    write_text(set + "/objectset.json", R"({"objects": [
  {"name": "truck_001", "category": "truck", "mesh": "truck_001/truck.glb"}]})");
    const std::string recipe = ws.recipe("tiny.json", kTinyRecipe);
    const std::string out = ws.path("out");
    const CliResult r = run_ov9d_argv(single_args(recipe, out, {}, set));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "1 objects, 1 scenes, 4 frames (4 rendered")) << r.out;
    EXPECT_TRUE(contains(r.out, "4 frames with a depth_scale above the recipe's 0.1")) << r.out;
    const SceneCameras cameras = read_scene_camera(out + "/train/truck_001_000/scene_camera.json");
    ASSERT_EQ(cameras.size(), 4u);
    for (const auto& [im, camera] : cameras) {
        EXPECT_GT(camera.depth_scale, 0.1) << im;
        const DepthImage depth =
            read_depth_png(out + "/train/truck_001_000/depth/" + im_name(im) + ".png");
        EXPECT_EQ(std::count(depth.pixels.begin(), depth.pixels.end(), 65535), 0) << im;
    }
    EXPECT_EQ(read_json(out + "/camera.json")["depth_scale"], 0.1);  // the recipe's, as before
    const CliResult check = run_ov9d_argv({"check", out});
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
    EXPECT_TRUE(contains(check.out, " 0 errors")) << check.out;
}

TEST(RenderSingle, AFolderAnotherRecipeMadeIsRefusedUnlessForced) {
    Workspace ws("rs_other_recipe");
    const std::string a = ws.recipe("a.json", kTinyRecipe);
    const std::string b = ws.recipe(
        "b.json",
        R"({"views": 4, "camera": {"width": 64, "height": 48}, "spp": 8, "rgb": "png", "seed": 5})");
    const std::string dir = ws.path("out");
    const std::vector<std::string> only = {"--only", "can_001"};
    const CliResult ra = run_ov9d_argv(single_args(a, dir, only));
    ASSERT_EQ(ra.exit_code, 0) << ra.err;
    const Tree before = read_tree(dir);
    ASSERT_EQ(before.count("train/can_001_000/rgb/000000.png"), 1u);

    const CliResult rb = run_ov9d_argv(single_args(b, dir, only));
    EXPECT_EQ(rb.exit_code, 1);
    const std::string line = error_line(rb.err);
    EXPECT_EQ(line.rfind("error: " + dir + ": ", 0), 0u) << rb.err;
    EXPECT_TRUE(contains(line, "differs in: spp")) << line;
    EXPECT_TRUE(contains(line, "--force")) << line;
    EXPECT_EQ(tree_differences(before, read_tree(dir)), "");  // not a byte touched

    const CliResult forced = run_ov9d_argv(single_args(b, dir, {"--only", "can_001", "--force"}));
    ASSERT_EQ(forced.exit_code, 0) << forced.err;
    EXPECT_TRUE(contains(forced.out, "4 frames (4 rendered, 0 already done)")) << forced.out;
    const Tree after = read_tree(dir);
    for (int im = 0; im < 4; ++im) {
        const std::string rgb = "train/can_001_000/rgb/" + im_name(im) + ".png";
        ASSERT_EQ(after.count(rgb), 1u) << rgb;
        EXPECT_NE(after.at(rgb), before.at(rgb)) << rgb << ": 8 spp, not 4";
    }
    EXPECT_EQ(read_json(dir + "/.ov9d/run.json")["recipe"]["spp"], 8);

    // A folder ov9d did not make.
    const std::string foreign = ws.path("foreign");
    write_text(foreign + "/notes.txt", "mine\n");
    const CliResult rf = run_ov9d_argv(single_args(a, foreign, only));
    EXPECT_EQ(rf.exit_code, 1);
    EXPECT_EQ(error_line(rf.err).rfind("error: " + foreign + ": is not empty", 0), 0u) << rf.err;
    EXPECT_TRUE(contains(rf.err, "--force")) << rf.err;
    EXPECT_EQ(read_tree(foreign), (Tree{{"notes.txt", "mine\n"}}));
}

// A full disk, simulated with a file size limit in the child: writes past it fail with EFBIG.
TEST(RenderSingle, AFullDiskFailsCleanlyAndARunAfterItFinishesTheJob) {
    Workspace ws("rs_full_disk");
    const std::string recipe = ws.recipe("big.json", kFullDiskRecipe);
    const std::string ref = ws.path("ref"), out = ws.path("out");
    // --jobs 1: the views are written in order, so the failing one is known.
    const std::vector<std::string> extra = {"--only", "can_001", "--jobs", "1"};
    const CliResult rr = run_ov9d_argv(single_args(recipe, ref, extra));
    ASSERT_EQ(rr.exit_code, 0) << rr.err;
    const Tree want = read_tree(ref);

    // The largest file of each view, and of what is written before the first frame.
    std::vector<size_t> view_size(6, 0);
    size_t before_frames = 0;
    for (const auto& [path, bytes] : want) {
        if (path.rfind("train/can_001_000/", 0) == 0 && path.find(".json") == std::string::npos) {
            const int im = std::stoi(fs::path(path).filename().string().substr(0, 6));
            ASSERT_LT(im, 6);
            view_size[size_t(im)] = std::max(view_size[size_t(im)], bytes.size());
        } else if (path.rfind(".ov9d/", 0) == 0 || path.rfind("models/obj_", 0) == 0) {
            before_frames = std::max(before_frames, bytes.size());
        }
    }
    // The first view with a file larger than everything before it: the limit lies between.
    int failing = -1;
    size_t below = before_frames;
    for (int v = 0; v < 6 && failing < 0; ++v) {
        if (v > 0 && view_size[size_t(v)] > below) failing = v;
        below = std::max(below, view_size[size_t(v)]);
    }
    ASSERT_GT(failing, 0) << "no view outgrows the ones before it; pick another seed";
    below = before_frames;
    for (int v = 0; v < failing; ++v) below = std::max(below, view_size[size_t(v)]);
    const long long limit = (static_cast<long long>(below) + view_size[size_t(failing)]) / 2;

    const CliResult full = run_ov9d_argv(single_args(recipe, out, extra), limit);
    EXPECT_EQ(full.exit_code, 1) << "limit " << limit << " bytes, view " << failing
                                 << " has a file of " << view_size[size_t(failing)] << "\n"
                                 << full.out << full.err;
    const std::string line = error_line(full.err);
    EXPECT_EQ(line.rfind("error: " + out + "/train/can_001_000/", 0), 0u) << full.err;
    EXPECT_TRUE(contains(line, im_name(failing))) << line;
    for (const char* crash : {"terminate", "Abort", "Assertion", "Segmentation"})
        EXPECT_FALSE(contains(full.err, crash)) << full.err;
    // The views before the failing one are done and whole; the failing one is not done.
    EXPECT_EQ(expect_recorded_frames_whole(out, 320, 240), failing);
    EXPECT_FALSE(fs::exists(out + "/.ov9d/frames/train/can_001_000/" + im_name(failing) + ".json"));
    EXPECT_EQ(temporaries(out), std::vector<std::string>{});

    const CliResult rerun = run_ov9d_argv(single_args(recipe, out, extra));
    ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
    EXPECT_TRUE(contains(rerun.out, "6 frames (" + std::to_string(6 - failing) + " rendered, " +
                                        std::to_string(failing) + " already done)"))
        << rerun.out;
    EXPECT_EQ(tree_differences(want, read_tree(out)), "");
}

TEST(RenderSingle, BadViewRangesAndUnknownObjectsAreRefused) {
    Workspace ws("rs_view_range");
    const std::string recipe = ws.recipe("tiny.json", kTinyRecipe);
    const std::string out = ws.path("out");
    for (const char* range : {"5:3", "x", "0:99"}) {
        const CliResult r = run_ov9d_argv(single_args(recipe, out, {"--view-range", range}));
        EXPECT_EQ(r.exit_code, 1) << range;
        const std::string line = error_line(r.err);
        EXPECT_EQ(line.rfind("error: --view-range: ", 0), 0u) << range << ": " << r.err;
        EXPECT_TRUE(contains(line, range)) << line;
        EXPECT_FALSE(fs::exists(out)) << range;
    }
    const CliResult r = run_ov9d_argv(single_args(recipe, out, {"--only", "nosuch"}));
    EXPECT_EQ(r.exit_code, 1);
    const std::string line = error_line(r.err);
    EXPECT_EQ(line.rfind("error: " + kManifest + ": ", 0), 0u) << r.err;
    EXPECT_TRUE(contains(line, "'nosuch'")) << line;
    EXPECT_TRUE(contains(line, "--only")) << line;
    EXPECT_FALSE(fs::exists(out));
}

TEST(RenderSingle, LayoutFollowsBopAndOo3d9dNaming) {
    Workspace ws("rs_layout");
    const std::string recipe = ws.recipe("tiny.json", kTinyRecipe);
    const std::string out = ws.path("out");
    const CliResult r = run_ov9d_argv(single_args(recipe, out, {"--annotations", kAnnotations}));
    ASSERT_EQ(r.exit_code, 0) << r.err;

    // Objects in the manifest's order: obj_id = position + 1.
    Json manifest = read_json(kManifest);
    Json objects = read_json(out + "/objects.json");
    ASSERT_EQ(objects.size(), manifest["objects"].size());
    std::set<std::string> categories;
    for (size_t i = 0; i < manifest["objects"].size(); ++i) {
        Json& m = manifest["objects"][i];
        Json& o = objects[std::to_string(i + 1)];
        EXPECT_EQ(o["name"], m["name"]) << i;
        EXPECT_EQ(o["category"], m["category"]) << i;
        EXPECT_EQ(o["mesh"], m["mesh"]) << i;
        categories.insert(m["category"].get<std::string>());
    }
    EXPECT_EQ(objects["2"]["symmetry_class"], "continuous");  // annotations/can_001.json
    EXPECT_EQ(objects["3"]["symmetry_class"], "none");        // annotations/duck_001.json
    // The categories, sorted: the class id is the index.
    Json class_list = read_json(out + "/class_list.json");
    EXPECT_EQ(class_list, Json(std::vector<std::string>(categories.begin(), categories.end())));
    EXPECT_EQ(class_list, Json::array({"bottle", "can", "duck", "teapot"}));

    // Scene folders <name>_000, from which OO3D-9D's loader takes the category.
    std::vector<std::string> scenes;
    for (const auto& e : fs::directory_iterator(out + "/train"))
        scenes.push_back(e.path().filename().string());
    std::sort(scenes.begin(), scenes.end());
    ASSERT_EQ(scenes, (std::vector<std::string>{"bottle_001_000", "can_001_000", "duck_001_000",
                                                "teapot_001_000"}));
    EXPECT_EQ(oo3d9d_category_of_folder("bottle_001_000"), "bottle");
    for (size_t i = 0; i < scenes.size(); ++i)
        EXPECT_EQ(oo3d9d_category_of_folder(scenes[i]), objects[std::to_string(i + 1)]["category"]);

    EXPECT_EQ(slurp(out + "/models_info_with_symmetry.json"),
              slurp(out + "/models/models_info.json"));
    Json models_info = read_json(out + "/models/models_info.json");
    ASSERT_EQ(models_info.size(), 4u);
    EXPECT_TRUE(models_info["2"].contains("symmetries_continuous")) << models_info["2"].dump();

    Json camera = read_json(out + "/camera.json");
    EXPECT_EQ(camera["depth_scale"], 0.1);
    EXPECT_EQ(camera["width"], 64);
    EXPECT_EQ(camera["height"], 48);

    const char* extent_keys[] = {"min_x", "min_y", "min_z", "size_x", "size_y", "size_z"};
    for (size_t i = 0; i < kNames.size(); ++i) {
        const int obj_id = int(i) + 1;
        Json& info = models_info[std::to_string(obj_id)];
        const std::string scene = out + "/train/" + kNames[i] + "_000/";
        SCOPED_TRACE(kNames[i]);

        // scene_meta.json: the models_info extents and the annotation's symmetries, per image.
        Json annotation = read_json(kAnnotations + "/" + kNames[i] + ".json");
        Json meta = read_json(scene + "scene_meta.json");
        ASSERT_EQ(meta.size(), 4u);
        for (auto& [im, instances] : meta.items()) {
            ASSERT_EQ(instances.size(), 1u) << im;
            Json& m = instances[0];
            EXPECT_EQ(m["obj_id"], obj_id) << im;
            EXPECT_EQ(m["name"], kNames[i]) << im;
            for (const char* key : extent_keys) EXPECT_EQ(m[key], info[key]) << im << " " << key;
            for (const char* key : {"symmetries_continuous", "symmetries_discrete"}) {
                const Json want = annotation.value(key, Json::array());
                EXPECT_TRUE(json_near(m[key], want, 1e-9))
                    << im << " " << key << ": " << m[key].dump() << " vs " << want.dump();
            }
        }

        // Every camera looks at the object's centre (the model origin) from 3–5 diagonals.
        const double diagonal = std::sqrt(std::pow(info["size_x"].get<double>(), 2) +
                                          std::pow(info["size_y"].get<double>(), 2) +
                                          std::pow(info["size_z"].get<double>(), 2));
        const SceneGt gt = read_scene_gt(scene + "scene_gt.json");  // checks R is a rotation
        const SceneCameras cameras = read_scene_camera(scene + "scene_camera.json");
        ASSERT_EQ(gt.size(), 4u);
        for (const auto& [im, instances] : gt) {
            ASSERT_EQ(instances.size(), 1u);
            EXPECT_EQ(instances[0].obj_id, obj_id);
            const Vec3 t = instances[0].cam_from_model.t;
            EXPECT_NEAR(t.x(), 0, 1e-9 * t.norm()) << im;
            EXPECT_NEAR(t.y(), 0, 1e-9 * t.norm()) << im;
            EXPECT_GE(t.norm(), 3 * diagonal * (1 - 1e-12)) << im;
            EXPECT_LE(t.norm(), 5 * diagonal * (1 + 1e-12)) << im;
            ASSERT_TRUE(cameras.at(im).cam_from_world.has_value());
            EXPECT_EQ(cameras.at(im).cam_from_world->t, t);  // world = model frame
            EXPECT_EQ(cameras.at(im).depth_scale, 0.1);
        }
    }
}

}  // namespace
}  // namespace ov9d::test
