// `ov9d render multi` end to end on the example objects: objects settled in the room and seen by
// cameras; the same bytes whatever --jobs, one scene alone as in the full run, a dataset that
// `ov9d check`, `estimate`, `eval` and `vis` read and whose oracle poses are exact, annotated
// objects inside the room, and refusals with one `error:` line; measured after physics (no
// object inside another, none floating) and resumable after SIGKILL.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "file_tree.h"
#include "killed_runs.h"
#include "ov9d/core/transform.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/predictions.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/mesh/load_mesh.h"
#include "physics/physics_test_util.h"
#include "process_kill.h"
#include "run_cli.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;

const std::string kObjects = std::string(OV9D_SOURCE_DIR) + "/examples/objects";
const std::string kAnnotations = std::string(OV9D_SOURCE_DIR) + "/annotations";
// Two scenes of three captures each, three images a folder: one folder per scene.
const char* const kTinyRecipe =
    R"({"scenes": 2, "captures": {"count": 3}, "images_per_folder": 3,
        "camera": {"width": 96, "height": 72}, "spp": 2, "rgb": "png", "seed": 4})";

std::vector<std::string> multi_args(const std::string& recipe, const std::string& out,
                                    const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"render", "multi", "--objects", kObjects,        "--recipe",
                                     recipe,   "--out", out,         "--annotations", kAnnotations};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

class RenderMulti : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new std::string(make_temp_dir("render_multi"));
        write_text(*dir_ + "/tiny.json", kTinyRecipe);
        one_ = new CliResult(run_ov9d_argv(multi_args(recipe(), *dir_ + "/one", {"--jobs", "1"})));
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
        delete one_;
    }
    void SetUp() override { ASSERT_EQ(one_->exit_code, 0) << one_->err; }
    static std::string recipe() { return *dir_ + "/tiny.json"; }
    static std::string one() { return *dir_ + "/one"; }

    static std::string* dir_;
    static CliResult* one_;
};
std::string* RenderMulti::dir_ = nullptr;
CliResult* RenderMulti::one_ = nullptr;

TEST_F(RenderMulti, SameBytesWhateverTheThreadCount) {
    EXPECT_NE(one_->out.find("2 scenes, 6 frames (6 rendered, 0 already done) in 2 scene folders"),
              std::string::npos)
        << one_->out;
    // The example set's 4 objects are fewer than the 5–20 a scene draws, and the summary says so.
    EXPECT_NE(one_->out.find("the object set's 4 objects are fewer than the "), std::string::npos)
        << one_->out;
    const std::string two = *dir_ + "/two";
    const CliResult r = run_ov9d_argv(multi_args(recipe(), two, {"--jobs", "2"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Tree a = read_tree(one()), b = read_tree(two);
    EXPECT_EQ(tree_differences(a, b), "");
    EXPECT_TRUE(a.count("train/000000/scene_gt.json"));
    EXPECT_TRUE(a.count("train/000001/rgb/000002.png"));
    // Run again: everything is done already, nothing changes.
    const CliResult again = run_ov9d_argv(multi_args(recipe(), two));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_NE(again.out.find("(0 rendered, 6 already done)"), std::string::npos) << again.out;
    EXPECT_EQ(tree_differences(a, read_tree(two)), "");
}

TEST_F(RenderMulti, OneSceneAloneIsThatSceneOfTheFullRun) {
    const std::string alone = *dir_ + "/alone";
    const CliResult r = run_ov9d_argv(multi_args(recipe(), alone, {"--only-scenes", "1:2"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Tree full = read_tree(one()), part = read_tree(alone);
    int compared = 0;
    for (const auto& [path, bytes] : part) {
        if (path.rfind("train/000001/", 0) != 0) continue;
        ASSERT_TRUE(full.count(path)) << path;
        EXPECT_TRUE(full.at(path) == bytes) << path;
        ++compared;
    }
    EXPECT_GE(compared, 3 * 3 + 4);  // 3 images × (rgb, depth, nocs) and the scene files
    EXPECT_FALSE(part.count("train/000000/scene_gt.json"));
}

TEST_F(RenderMulti, CheckEstimateEvalAndVisReadItAndTheOraclePosesAreExact) {
    const CliResult check = run_ov9d_argv({"check", one()});
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
    EXPECT_NE(check.out.find(" 0 errors"), std::string::npos) << check.out;

    const std::string pred = *dir_ + "/oracle.json";
    const CliResult est = run_ov9d_argv(
        {"estimate", "--dataset", one(), "--method", "nocs", "--nocs", "gt", "--out", pred});
    ASSERT_EQ(est.exit_code, 0) << est.err;
    const PredictionsFile predictions = read_predictions_json(pred);
    int posed = 0;
    for (const Prediction& p : predictions.predictions) {
        const std::string scene = one() + "/train/" + p.scene;
        const SceneGtInstance gt = read_scene_gt(scene + "/scene_gt.json").at(p.im_id)[p.gt_index];
        const SceneGtInfo info =
            read_scene_gt_info(scene + "/scene_gt_info.json").at(p.im_id)[p.gt_index];
        if (info.visib_fract <= 0.1) continue;
        SCOPED_TRACE(p.scene + " im " + std::to_string(p.im_id) + " gt " +
                     std::to_string(p.gt_index));
        ASSERT_TRUE(p.fit.ok()) << p.fit.detail;
        const Mat3 dR = gt.cam_from_model.R.transpose() * p.fit.pose.R;
        const double angle_deg =
            std::acos(std::clamp((dR.trace() - 1) / 2, -1.0, 1.0)) * 180 / M_PI;
        EXPECT_LT(angle_deg, 0.1);
        EXPECT_LT((gt.cam_from_model.t - p.fit.pose.t).norm(), 1.0);  // mm
        ++posed;
    }
    EXPECT_GT(posed, 6);

    // eval scores the oracle on it: at least the instances posed above count within 5° 5 cm,
    // and the report has a row per category of the set. vis draws its images.
    const std::string report = *dir_ + "/oracle_report";
    const CliResult ev =
        run_ov9d_argv({"eval", "--dataset", one(), "--pred", pred, "--out", report});
    ASSERT_EQ(ev.exit_code, 0) << ev.err;
    const Json scores = read_json(report + "/report.json");
    for (const char* category : {"bottle", "can", "duck", "teapot"})
        EXPECT_TRUE(scores["categories"].contains(category)) << category << ": " << ev.out;
    double instances = 0, within = 0;
    for (const auto& [category, row] : scores["categories"].items()) {
        instances += row["instances"].get<double>();
        within += row["5°5cm"].get<double>() * row["instances"].get<double>();
    }
    EXPECT_EQ(instances, double(predictions.predictions.size())) << ev.out;
    EXPECT_GE(within + 1e-6, double(posed)) << ev.out;
    const CliResult vis = run_ov9d_argv(
        {"vis", "--dataset", one(), "--pred", pred, "--out", *dir_ + "/vis", "--max-images", "1"});
    ASSERT_EQ(vis.exit_code, 0) << vis.err;
    const Rgb8Image drawn = read_rgb_image(*dir_ + "/vis/train/000000/000000.png");
    EXPECT_GT(drawn.width, 96);  // the image beside its NOCS panels
    EXPECT_TRUE(fs::exists(*dir_ + "/vis/train/000001/contact_sheet.png"));
}

TEST_F(RenderMulti, AnnotatedObjectsLieInTheRoomAndRestOnSomething) {
    // World = cam_from_world⁻¹ · cam_from_model, measured on the dataset's own models (mm) with
    // an inside test that shares nothing with Bullet (qhull's hulls, surface samples): no object
    // deep inside another, and each on the floor (z = 0) or touching another object.
    const std::string scene = one() + "/train/000000";
    const SceneCameras cameras = read_scene_camera(scene + "/scene_camera.json");
    const SceneGt gt = read_scene_gt(scene + "/scene_gt.json");
    ASSERT_EQ(gt.size(), 3u);
    std::map<int, MeasuredBody> bodies;  // by obj_id
    double deepest = -1e9;
    const auto body = [&](int obj_id) -> const MeasuredBody& {
        if (!bodies.count(obj_id)) {
            char name[32];
            std::snprintf(name, sizeof name, "/models/obj_%06d.ply", obj_id);
            bodies.emplace(obj_id, measured(load_mesh(one() + name), 7, 2000));
        }
        return bodies.at(obj_id);
    };
    for (const auto& [im, instances] : gt) {
        SCOPED_TRACE("image " + std::to_string(im));
        ASSERT_TRUE(cameras.at(im).cam_from_world.has_value());
        const RigidTransform world_from_cam = cameras.at(im).cam_from_world->inverse();
        ASSERT_GE(instances.size(), 3u);  // 5–20 drawn; a few may leave the room
        std::vector<RigidTransform> world_from_model;
        for (const SceneGtInstance& g : instances) {
            world_from_model.push_back(world_from_cam * g.cam_from_model);
            const Vec3 centre_world = world_from_model.back().t;
            EXPECT_LT(std::abs(centre_world.x()), 2000);
            EXPECT_LT(std::abs(centre_world.y()), 2000);
        }
        int on_others = 0;
        for (size_t a = 0; a < instances.size(); ++a) {
            SCOPED_TRACE("instance " + std::to_string(a));
            const MeasuredBody& ma = body(instances[a].obj_id);
            const double low = lowest_z(ma, world_from_model[a]);
            EXPECT_GT(low, -0.5);  // not sunk into the floor beyond the hull's simplification
            double nearest = 1e9;
            for (size_t b = 0; b < instances.size(); ++b) {
                if (b == a) continue;
                const double depth = penetration(ma, world_from_model[a], body(instances[b].obj_id),
                                                 world_from_model[b]);
                // Bullet lets resting contacts sink into the two 1 mm margins and a little past
                // them: 1.07 mm of the can into the bottle's hull here, 0.23 mm in the physics
                // stage's pile. 1.5 mm is small beside objects of 80–250 mm.
                EXPECT_LT(depth, 1.5) << "into instance " << b;
                deepest = std::max(deepest, depth);
                nearest = std::min(nearest, -depth);
            }
            // On the floor (its margin, 1 mm, above it) or within both margins of another's hull.
            EXPECT_TRUE(low < 2.0 || nearest < 3.0)
                << "floating: lowest point " << low << " mm, nearest object " << nearest << " mm";
            if (low >= 2.0) ++on_others;
        }
        if (im == 0) std::printf("%d of %zu objects rest on others\n", on_others, instances.size());
    }
    std::printf("deepest sample inside another object's hull: %.3f mm\n", deepest);
}

// Killed with SIGKILL at random moments (amid physics, frames and scene files) and run again
// until it finishes: the same bytes as an uninterrupted run, no temporaries, and every frame
// marked done whole after each kill.
TEST_F(RenderMulti, KilledAtRandomMomentsAndRunAgainGivesTheSameBytes) {
    write_text(*dir_ + "/kill.json",
               R"({"scenes": 2, "captures": {"count": 3}, "images_per_folder": 3,
                   "camera": {"width": 128, "height": 96}, "spp": 16, "rgb": "png", "seed": 9})");
    const std::string ref = *dir_ + "/kill_ref", out = *dir_ + "/killed";
    const CliResult rr = run_ov9d_argv(multi_args(*dir_ + "/kill.json", ref));
    ASSERT_EQ(rr.exit_code, 0) << rr.err;
    const Tree want = read_tree(ref);
    KillPlan plan;
    plan.args = multi_args(*dir_ + "/kill.json", out, {"--jobs", "1"});
    plan.out = out;
    plan.total_frames = 6;
    plan.width = 128;
    plan.height = 96;
    plan.log_dir = *dir_;
    plan.delay_seed = 20261216;
    plan.max_delay_ms = 1500;  // a scene's physics takes 1–3 s before its first frame
    const KillHistory h = kill_and_rerun_until_done(plan);
    ASSERT_TRUE(h.finished) << h.log;
    EXPECT_GE(h.kills, 3) << h.log;
    EXPECT_GE(h.mid_run_kills, 1) << h.log;
    EXPECT_EQ(int(frame_records(out).size()), 6) << h.log;
    EXPECT_EQ(temporaries(out), std::vector<std::string>{}) << h.log;
    EXPECT_EQ(tree_differences(want, read_tree(out)), "") << h.log;
    std::printf("%s", h.log.c_str());
}

// Physics cut short (a quarter second: the objects still fall) is used as it stood, and the
// summary counts the scene; the recipe's full-length scenes above are all at rest.
TEST_F(RenderMulti, ScenesStillMovingAtTheTimeLimitAreCounted) {
    EXPECT_EQ(one_->out.find("still moving"), std::string::npos) << one_->out;
    write_text(*dir_ + "/short.json",
               R"({"scenes": 1, "captures": {"count": 1}, "camera": {"width": 64, "height": 48},
                   "spp": 1, "rgb": "png", "seed": 4,
                   "physics": {"min_time_s": 0.25, "max_time_s": 0.25, "check_interval_s": 0.25}})");
    const CliResult r = run_ov9d_argv(multi_args(*dir_ + "/short.json", *dir_ + "/short"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("1 scenes were still moving at the recipe's physics.max_time_s"),
              std::string::npos)
        << r.out;
}

TEST_F(RenderMulti, BadInputIsOneErrorLine) {
    const CliResult range =
        run_ov9d_argv(multi_args(recipe(), *dir_ + "/bad", {"--only-scenes", "2:1"}));
    EXPECT_EQ(range.exit_code, 1);
    EXPECT_EQ(range.err.rfind("error: --only-scenes: '2:1' is empty", 0), 0u) << range.err;
    const CliResult past =
        run_ov9d_argv(multi_args(recipe(), *dir_ + "/bad", {"--only-scenes", "1:9"}));
    EXPECT_EQ(past.exit_code, 1);
    EXPECT_NE(past.err.find("is not within the 2 scenes"), std::string::npos) << past.err;
    write_text(*dir_ + "/typo.json", R"({"scenes": 1, "captures": {"cont": 2}})");
    const CliResult typo = run_ov9d_argv(multi_args(*dir_ + "/typo.json", *dir_ + "/bad"));
    EXPECT_EQ(typo.exit_code, 1);
    EXPECT_NE(typo.err.find("unknown key 'captures.cont' (did you mean 'captures.count'?)"),
              std::string::npos)
        << typo.err;
    EXPECT_FALSE(fs::exists(*dir_ + "/bad"));
    // A folder made by another recipe is refused, naming what differs.
    write_text(*dir_ + "/other.json",
               R"({"scenes": 2, "captures": {"count": 3}, "images_per_folder": 3,
                   "camera": {"width": 96, "height": 72}, "spp": 4, "rgb": "png", "seed": 4})");
    const CliResult other = run_ov9d_argv(multi_args(*dir_ + "/other.json", one()));
    EXPECT_EQ(other.exit_code, 1);
    EXPECT_NE(other.err.find("a recipe that differs in: spp"), std::string::npos) << other.err;
}

}  // namespace
}  // namespace ov9d::test
