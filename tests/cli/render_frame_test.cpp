// `ov9d render frame` end to end on a real textured mesh: every file of the one-frame dataset
// decodes with the io readers, and its numbers agree with each other and with the geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ov9d/core/camera.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/render/color.h"
#include "run_cli.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;
const std::string kFuze = std::string(OV9D_TEST_DATA) + "/meshes/fuze.obj";
constexpr int kW = 160, kH = 120;

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

// The fast frame the tests share: 160×120 (K scaled from YCB-V's), 4 spp.
std::string frame_args(const std::string& out) {
    return "render frame --object " + quoted(kFuze) + " --unit m --out " + quoted(out) +
           " --spp 4 --width 160 --height 120";
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Every file below `root`, relative, sorted.
std::vector<std::string> all_files(const fs::path& root) {
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(root))
        if (e.is_regular_file()) files.push_back(fs::relative(e.path(), root).string());
    std::sort(files.begin(), files.end());
    return files;
}

class RenderFrame : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        out_ = new std::string(make_temp_dir("render_frame") + "/fuze");
        result_ = new CliResult(run_ov9d(frame_args(*out_)));
    }
    static void TearDownTestSuite() {
        fs::remove_all(fs::path(*out_).parent_path());
        delete out_;
        delete result_;
    }
    void SetUp() override { ASSERT_EQ(result_->exit_code, 0) << result_->err; }

    static fs::path path(const std::string& rel) { return fs::path(*out_) / rel; }
    static fs::path scene(const std::string& rel) { return path("train/fuze_000/" + rel); }

    static std::string* out_;
    static CliResult* result_;
};
std::string* RenderFrame::out_ = nullptr;
CliResult* RenderFrame::result_ = nullptr;

TEST_F(RenderFrame, WritesTheDatasetLayoutAndNothingElse) {
    const std::vector<std::string> want = {
        // The dataset session's bookkeeping, as `render single` keeps it (hidden from readers).
        ".ov9d/frames/train/fuze_000/000000.json",
        ".ov9d/objects/000001.json",
        ".ov9d/run.json",
        "camera.json",
        "class_list.json",
        "models/models_info.json",
        "models/obj_000001.ply",
        "models/obj_000001.png",  // the texture, beside the PLY that names it
        "models_info_with_symmetry.json",
        "objects.json",
        "preview.png",
        "train/fuze_000/depth/000000.png",
        "train/fuze_000/mask/000000_000000.png",
        "train/fuze_000/mask_visib/000000_000000.png",
        "train/fuze_000/nocs/000000.png",
        "train/fuze_000/rgb/000000.png",
        "train/fuze_000/scene_camera.json",
        "train/fuze_000/scene_gt.json",
        "train/fuze_000/scene_gt_info.json",
        "train/fuze_000/scene_meta.json",
    };
    EXPECT_EQ(all_files(*out_), want);  // no temporaries left behind
    // Timings of every stage on stderr, one summary line on stdout.
    for (const char* stage : {"load", "bvh", "gt", "rgb", "write"})
        EXPECT_NE(result_->err.find(std::string("render frame: ") + stage), std::string::npos)
            << result_->err;
    EXPECT_EQ(std::count(result_->out.begin(), result_->out.end(), '\n'), 1) << result_->out;
    EXPECT_NE(result_->out.find("fuze"), std::string::npos);
}

TEST_F(RenderFrame, EveryFileDecodesWithTheIoReaders) {
    const CameraJson cam = read_camera_json(path("camera.json").string());
    EXPECT_EQ(cam.width, kW);
    EXPECT_EQ(cam.height, kH);
    EXPECT_EQ(cam.depth_scale, 0.1);
    const Camera ycbv = ycbv_camera();
    EXPECT_NEAR(cam.fx, ycbv.fx() * kW / 640.0, 1e-9);
    EXPECT_NEAR(cam.fy, ycbv.fy() * kH / 480.0, 1e-9);
    EXPECT_NEAR(cam.cx, ycbv.cx() * kW / 640.0, 1e-9);
    EXPECT_NEAR(cam.cy, ycbv.cy() * kH / 480.0, 1e-9);

    const Json objects = read_json(path("objects.json").string());
    EXPECT_EQ(objects["1"]["name"], "fuze");
    EXPECT_EQ(objects["1"]["category"], "fuze");
    EXPECT_EQ(objects["1"]["mesh"], kFuze);
    EXPECT_EQ(objects["1"]["symmetry_class"], "none");
    EXPECT_EQ(read_json(path("class_list.json").string()), Json::array({"fuze"}));

    const ModelsInfo models = read_models_info(path("models/models_info.json").string());
    ASSERT_EQ(models.size(), 1u);
    EXPECT_NEAR(models.at(1).bbox_size_mm.z(), 215.0, 1.0);
    EXPECT_EQ(slurp(path("models_info_with_symmetry.json")),
              slurp(path("models/models_info.json")));
    EXPECT_EQ(slurp(path("models/obj_000001.ply")).substr(0, 4), "ply\n");

    const Json meta = read_json(scene("scene_meta.json").string());
    const Json& inst = meta["0"][0];
    EXPECT_EQ(inst["obj_id"], 1);
    EXPECT_EQ(inst["name"], "fuze");
    EXPECT_EQ(inst["category"], "fuze");
    const char* keys[] = {"min_x", "min_y", "min_z", "size_x", "size_y", "size_z"};
    const ObjectInfo& info = models.at(1);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(inst[keys[k]].get<double>(), info.bbox_min_mm[k]);
        EXPECT_EQ(inst[keys[k + 3]].get<double>(), info.bbox_size_mm[k]);
    }
    EXPECT_EQ(inst["symmetries_discrete"], Json::array());
    EXPECT_EQ(inst["symmetries_continuous"], Json::array());

    EXPECT_EQ(read_rgb_image(scene("rgb/000000.png").string()).width, kW);
    EXPECT_EQ(read_depth_png(scene("depth/000000.png").string()).height, kH);
    EXPECT_EQ(read_nocs_png(scene("nocs/000000.png").string()).width, kW);
    EXPECT_EQ(read_mask_png(scene("mask/000000_000000.png").string()).width, kW);
    EXPECT_EQ(read_mask_png(scene("mask_visib/000000_000000.png").string()).width, kW);
    const Rgb8Image preview = read_rgb_image(path("preview.png").string());
    EXPECT_EQ(preview.width, 4 * kW);
    EXPECT_GT(preview.height, kH);

    const DatasetSummary ds = scan_dataset(*out_);
    ASSERT_EQ(ds.scenes.size(), 1u);
    EXPECT_EQ(ds.scenes[0].split, "train");
    EXPECT_EQ(ds.scenes[0].name, "fuze_000");
    EXPECT_EQ(ds.images, 1);
    EXPECT_EQ(ds.instances, 1);
    EXPECT_EQ(ds.obj_ids, std::vector<int>{1});
}

TEST_F(RenderFrame, PoseIsTheLookAtCameraAtFourDiagonals) {
    const ModelsInfo models = read_models_info(path("models/models_info.json").string());
    const double diag = models.at(1).diagonal_mm();
    const SceneGt gt = read_scene_gt(scene("scene_gt.json").string());
    const SceneCameras cams = read_scene_camera(scene("scene_camera.json").string());
    ASSERT_EQ(gt.at(0).size(), 1u);
    const RigidTransform cam_from_model = gt.at(0)[0].cam_from_model;
    EXPECT_EQ(gt.at(0)[0].obj_id, 1);
    EXPECT_NEAR(cam_from_model.t.norm(), 4 * diag, 1e-6);
    // The object's centre is on the optical axis; world = model frame.
    EXPECT_NEAR(cam_from_model.t.x(), 0, 1e-9);
    EXPECT_NEAR(cam_from_model.t.y(), 0, 1e-9);
    ASSERT_TRUE(cams.at(0).cam_from_world.has_value());
    EXPECT_EQ(cams.at(0).cam_from_world->R, cam_from_model.R);
    EXPECT_EQ(cams.at(0).cam_from_world->t, cam_from_model.t);
    EXPECT_EQ(cams.at(0).depth_scale, 0.1);
    // Model up (+y) points up in the image, and the default view is 25° above the xz plane.
    const Vec3 up_cam = cam_from_model.R * Vec3::UnitY();
    EXPECT_LT(up_cam.y(), 0);
    const Vec3 eye_model = cam_from_model.inverse().t;
    EXPECT_NEAR(std::asin(eye_model.normalized().y()) * 180 / M_PI, 25.0, 1e-9);
}

// The central consistency check: each visible pixel's depth, back-projected through K and moved
// into the model frame by the inverse of scene_gt's pose, has the NOCS that the NOCS PNG holds.
TEST_F(RenderFrame, NocsIsTheNocsOfTheBackProjectedDepth) {
    const CameraJson cj = read_camera_json(path("camera.json").string());
    Camera cam;
    cam.K << cj.fx, 0, cj.cx, 0, cj.fy, cj.cy, 0, 0, 1;
    const double diag =
        read_models_info(path("models/models_info.json").string()).at(1).diagonal_mm();
    const RigidTransform model_from_cam =
        read_scene_gt(scene("scene_gt.json").string()).at(0)[0].cam_from_model.inverse();
    const DepthImage depth = read_depth_png(scene("depth/000000.png").string());
    const NocsPngImage nocs = read_nocs_png(scene("nocs/000000.png").string());
    const MaskImage visib = read_mask_png(scene("mask_visib/000000_000000.png").string());

    int checked = 0;
    double worst = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const bool visible = visib.at(x, y) != 0;
            const bool has_nocs = nocs.at(x, y, 0) | nocs.at(x, y, 1) | nocs.at(x, y, 2);
            EXPECT_EQ(has_nocs, visible) << x << "," << y;
            EXPECT_EQ(depth.at(x, y) > 0, visible) << x << "," << y;  // nothing else in view
            if (!visible) continue;
            const double z = depth.at(x, y) * cj.depth_scale;
            const Vec3 p_cam = cam.back_project(Vec2(x + 0.5, y + 0.5), z);
            const Vec3 want = model_from_cam * p_cam / diag + Vec3::Constant(0.5);
            const Vec3 got(nocs.at(x, y, 0) / 65535.0, nocs.at(x, y, 1) / 65535.0,
                           nocs.at(x, y, 2) / 65535.0);
            // 1/1000 of the diagonal, plus the depth PNG's rounding (0.05 mm along z, longer
            // along the ray) and the NOCS PNG's (half a step per channel).
            const double tol = 1e-3 + 0.05 * p_cam.norm() / z / diag + 1e-5;
            const double err = (got - want).norm();
            worst = std::max(worst, err);
            EXPECT_LT(err, tol) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 300);
    RecordProperty("worst_nocs_error", std::to_string(worst));
}

TEST_F(RenderFrame, GtInfoCountsAreTheMaskCounts) {
    const SceneGtInfos infos = read_scene_gt_info(scene("scene_gt_info.json").string());
    ASSERT_EQ(infos.at(0).size(), 1u);
    const SceneGtInfo& info = infos.at(0)[0];
    const MaskImage mask = read_mask_png(scene("mask/000000_000000.png").string());
    const MaskImage visib = read_mask_png(scene("mask_visib/000000_000000.png").string());
    const DepthImage depth = read_depth_png(scene("depth/000000.png").string());
    int n_mask = 0, n_visib = 0, n_valid = 0;
    int x0 = kW, y0 = kH, x1 = -1, y1 = -1, vx0 = kW, vy0 = kH, vx1 = -1, vy1 = -1;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (mask.at(x, y)) {
                ++n_mask;
                n_valid += depth.at(x, y) > 0;
                x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x),
                y1 = std::max(y1, y);
            }
            if (visib.at(x, y)) {
                ++n_visib;
                vx0 = std::min(vx0, x), vy0 = std::min(vy0, y), vx1 = std::max(vx1, x),
                vy1 = std::max(vy1, y);
            }
        }
    EXPECT_GT(n_visib, 300);
    EXPECT_EQ(info.px_count_visib, n_visib);
    EXPECT_EQ(info.px_count_valid, n_valid);
    // Alone and inside the image: amodal = visible, and nothing is counted past the border.
    EXPECT_EQ(n_mask, n_visib);
    EXPECT_EQ(info.px_count_all, n_mask);
    EXPECT_EQ(info.visib_fract, 1.0);
    const std::array<int, 4> bbox_visib{vx0, vy0, vx1 - vx0, vy1 - vy0};
    const std::array<int, 4> bbox_obj{x0, y0, x1 - x0, y1 - y0};
    EXPECT_EQ(info.bbox_visib, bbox_visib);
    EXPECT_EQ(info.bbox_obj, bbox_obj);
    // The object sits in the middle of the frame.
    EXPECT_GT(x0, 0);
    EXPECT_GT(y0, 0);
    EXPECT_LT(x1, kW - 1);
    EXPECT_LT(y1, kH - 1);
}

TEST_F(RenderFrame, RgbShowsTheObjectOnTheGreyBackground) {
    const Rgb8Image rgb = read_rgb_image(scene("rgb/000000.png").string());
    const MaskImage visib = read_mask_png(scene("mask_visib/000000_000000.png").string());
    const SceneGtInfo info = read_scene_gt_info(scene("scene_gt_info.json").string()).at(0)[0];
    const std::uint8_t grey = encode_srgb8(0.3f);  // the constant environment
    // Away from the object's box (two pixels of margin for the box filter's edge pixels) the
    // image is the environment, exactly.
    const auto& b = info.bbox_obj;
    int background = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (x >= b[0] - 2 && x <= b[0] + b[2] + 2 && y >= b[1] - 2 && y <= b[1] + b[3] + 2)
                continue;
            for (int c = 0; c < 3; ++c) ASSERT_EQ(rgb.at(x, y, c), grey) << x << "," << y;
            ++background;
        }
    EXPECT_GT(background, kW * kH / 2);
    // On the object: most pixels differ from the background, and they are not all alike.
    int differ = 0, object = 0;
    double sum = 0, sum2 = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (!visib.at(x, y)) continue;
            ++object;
            int d = 0;
            for (int c = 0; c < 3; ++c) d += std::abs(int(rgb.at(x, y, c)) - int(grey));
            differ += d > 6;
            const double lum = rgb.at(x, y, 0) + rgb.at(x, y, 1) + rgb.at(x, y, 2);
            sum += lum;
            sum2 += lum * lum;
        }
    EXPECT_GT(differ, object / 2) << differ << " of " << object;
    const double mean = sum / object, spread = std::sqrt(sum2 / object - mean * mean);
    EXPECT_GT(spread, 5.0);
    RecordProperty("object_pixels_unlike_background",
                   std::to_string(differ) + "/" + std::to_string(object));
    RecordProperty("object_rgb_sum_stddev", std::to_string(spread));
}

TEST_F(RenderFrame, SameCommandSameBytes) {
    const std::string other = make_temp_dir("render_frame_again") + "/fuze";
    CliResult r = run_ov9d(frame_args(other));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> files = all_files(*out_);
    ASSERT_EQ(all_files(other), files);
    for (const std::string& f : files)
        EXPECT_TRUE(slurp(path(f)) == slurp(fs::path(other) / f)) << f;

    // Again into the same folder: it is a frame output, so it is overwritten, with the same bytes.
    CliResult again = run_ov9d(frame_args(other));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    ASSERT_EQ(all_files(other), files);
    for (const std::string& f : files)
        EXPECT_TRUE(slurp(path(f)) == slurp(fs::path(other) / f)) << f;
    // A different seed changes the RGB only.
    CliResult seeded = run_ov9d(frame_args(other) + " --seed 5");
    ASSERT_EQ(seeded.exit_code, 0) << seeded.err;
    EXPECT_NE(slurp(scene("rgb/000000.png")),
              slurp(fs::path(other) / "train/fuze_000/rgb/000000.png"));
    EXPECT_EQ(slurp(scene("nocs/000000.png")),
              slurp(fs::path(other) / "train/fuze_000/nocs/000000.png"));
    fs::remove_all(fs::path(other).parent_path());
}

TEST(RenderFrameCli, JpegRgbAndViewOptions) {
    const std::string out = make_temp_dir("render_frame_jpg") + "/f";
    CliResult r =
        run_ov9d(frame_args(out) + " --rgb jpg --azimuth 200 --elevation -90 --distance 6");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out + "/train/fuze_000/rgb/000000.jpg"));
    EXPECT_FALSE(fs::exists(out + "/train/fuze_000/rgb/000000.png"));
    EXPECT_EQ(read_rgb_image(out + "/train/fuze_000/rgb/000000.jpg").width, kW);
    const double diag = read_models_info(out + "/models/models_info.json").at(1).diagonal_mm();
    const RigidTransform pose =
        read_scene_gt(out + "/train/fuze_000/scene_gt.json").at(0)[0].cam_from_model;
    EXPECT_NEAR(pose.t.norm(), 6 * diag, 1e-6);
    // Straight from below: the camera looks along +y.
    EXPECT_NEAR((pose.R.transpose() * Vec3::UnitZ() - Vec3::UnitY()).norm(), 0, 1e-9);
    fs::remove_all(fs::path(out).parent_path());
}

// Bad input: one `error:` line naming what is wrong, a non-zero exit, and no output folder.
TEST(RenderFrameCli, BadInputIsAnErrorAndWritesNothing) {
    const std::string root = make_temp_dir("render_frame_bad");
    const std::string out = root + "/out";
    struct Case {
        std::string args;
        std::string message;
    } cases[] = {
        {"--object " + quoted(kFuze) + " --unit m --spp 0", "error: --spp: must be at least 1"},
        {"--object /nonexistent/mesh.obj", "error: /nonexistent/mesh.obj: mesh file not found"},
        {"--object " + quoted(kFuze) + " --unit furlong", "error: --unit: unknown unit"},
        {"--object " + quoted(kFuze) + " --unit m --rgb tiff", "error: --rgb: unknown"},
        {"--object " + quoted(kFuze) + " --unit m --distance 0", "error: --distance:"},
        {"--object " + quoted(kFuze) + " --unit m --elevation 95", "error: --elevation:"},
    };
    for (const Case& c : cases) {
        CliResult r = run_ov9d("render frame " + c.args + " --out " + quoted(out));
        EXPECT_EQ(r.exit_code, 1) << c.args;
        EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << c.args << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(r.out, "");
        EXPECT_FALSE(fs::exists(out)) << c.args;
    }
    // Options CLI11 itself rejects.
    EXPECT_NE(run_ov9d("render frame --object " + quoted(kFuze) + " --out " + quoted(out) +
                       " --width 100")
                  .exit_code,
              0);
    EXPECT_NE(run_ov9d("render frame --out " + quoted(out)).exit_code, 0);
    EXPECT_FALSE(fs::exists(out));
    fs::remove_all(root);
}

TEST(RenderFrameCli, RefusesAnUnrelatedFolderUnlessForced) {
    const std::string out = make_temp_dir("render_frame_busy");
    write_text(out + "/notes.txt", "mine");
    CliResult r = run_ov9d(frame_args(out));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("error: " + out + ": is not empty", 0), 0u) << r.err;
    EXPECT_EQ(all_files(out), std::vector<std::string>{"notes.txt"});

    CliResult forced = run_ov9d(frame_args(out) + " --force");
    EXPECT_EQ(forced.exit_code, 0) << forced.err;
    EXPECT_TRUE(fs::exists(out + "/train/fuze_000/scene_gt.json"));
    EXPECT_EQ(slurp(out + "/notes.txt"), "mine");

    // A frame output of another object is refused too: its scene would stay behind.
    const std::string other = std::string(OV9D_TEST_DATA) + "/meshes/teapot.stl";
    CliResult teapot = run_ov9d("render frame --object " + quoted(other) + " --out " + quoted(out) +
                                " --spp 1 --width 32 --height 24");
    EXPECT_EQ(teapot.exit_code, 1);
    EXPECT_NE(teapot.err.find("train/fuze_000"), std::string::npos) << teapot.err;
    EXPECT_FALSE(fs::exists(out + "/train/teapot_000"));
    fs::remove_all(out);
}

TEST(RenderFrameCli, HelpHasRealExamples) {
    CliResult h = run_ov9d("render frame --help");
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_NE(h.out.find("ov9d render frame --object tests/data/meshes/fuze.obj --unit m --out "
                         "/tmp/fuze --spp 16"),
              std::string::npos)
        << h.out;
    CliResult g = run_ov9d("render --help");
    EXPECT_EQ(g.exit_code, 0);
    EXPECT_NE(g.out.find("frame"), std::string::npos);
    EXPECT_NE(run_ov9d("render").exit_code, 0);  // the group needs a subcommand
}

}  // namespace
}  // namespace ov9d::test

namespace ov9d::test {
namespace {

TEST(RenderFrameCli, NameAndCategoryNameTheSceneAndTheObject) {
    const std::string out = make_temp_dir("frame_named");
    CliResult r = run_ov9d(frame_args(out) + " --name bottle_007");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out + "/train/bottle_007_000/scene_gt.json"));
    const nlohmann::json objects = nlohmann::json::parse(slurp(out + "/objects.json"));
    EXPECT_EQ(objects["1"]["name"], "bottle_007");
    EXPECT_EQ(objects["1"]["category"], "bottle");  // OmniObject3D's <category>_<NNN>
    EXPECT_EQ(slurp(out + "/class_list.json"), "[\n  \"bottle\"\n]");
    const std::string out2 = make_temp_dir("frame_named2");
    CliResult c = run_ov9d(frame_args(out2) + " --name fuze_can --category soda");
    ASSERT_EQ(c.exit_code, 0) << c.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(out2 + "/objects.json"))["1"]["category"], "soda");
}

}  // namespace
}  // namespace ov9d::test

namespace ov9d::test {
namespace {

// A 5 m object seen from 4 diagonals: its depth does not fit 16 bits at 0.1 mm, so the frame's
// depth_scale grows (recorded in scene_camera.json) instead of clamping, and `ov9d check`
// accepts the dataset, NOCS against depth included.
TEST(RenderFrameCli, AFiveMetreObjectGetsALargerDepthScaleNotClampedDepth) {
    const std::string out = make_temp_dir("frame_truck") + "/truck";
    const std::string truck = std::string(OV9D_TEST_DATA) + "/meshes/CesiumMilkTruck.glb";
    CliResult r = run_ov9d("render frame --object " + quoted(truck) + " --unit m --out " +
                           quoted(out) + " --spp 1 --width 160 --height 120");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("clamped"), std::string::npos) << r.err;
    const SceneCamera camera =
        read_scene_camera(out + "/train/cesiummilktruck_000/scene_camera.json").at(0);
    const double diag = read_models_info(out + "/models/models_info.json").at(1).diagonal_mm();
    ASSERT_GT(diag, 4000);  // the truck really is metres long
    // The farthest surface is within half a diagonal beyond the centre: 0.1 cannot hold it.
    EXPECT_GT(camera.depth_scale, 0.1);
    EXPECT_LE(camera.depth_scale, 1.0);
    const DepthImage depth = read_depth_png(out + "/train/cesiummilktruck_000/depth/000000.png");
    int surface = 0;
    for (std::uint16_t d : depth.pixels) {
        EXPECT_LT(d, 65535);
        if (d == 0) continue;
        ++surface;
        // Every visible depth lies within the object's reach of the camera (4 ± 0.5 diagonals).
        EXPECT_GT(d * camera.depth_scale, 3.4 * diag);
        EXPECT_LT(d * camera.depth_scale, 4.6 * diag);
    }
    EXPECT_GT(surface, 100);
    CliResult check = run_ov9d("check " + quoted(out));
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
    fs::remove_all(fs::path(out).parent_path());
}

}  // namespace
}  // namespace ov9d::test
