// `ov9d estimate` end to end on a hand-made scene whose every number is worked out here: one
// 40×30 image (fx = fy = 100, cx = 20, cy = 15) of a tilted plane of depth, and one instance per
// case — a good one with its predicted NOCS as .npy, .png and .exr, and every degenerate input
// the issue lists, each of which must give its own status, never a crash or an identity pose.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "../cli/run_cli.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/image_file.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/npy.h"
#include "ov9d/io/predictions.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 40, kH = 30;
constexpr double kF = 100, kCx = 20, kCy = 15, kDepthScale = 0.1;
// The object: model frame = camera frame shifted to (0, 0, 600), diagonal 200 mm; its NOCS is
// (p_cam − t) / 200 + 0.5.
const Vec3 kT(0, 0, 600);
constexpr double kDiagonal = 200;

// Depth of the plane z = 560 + 2u − v (mm), quantised as the PNG stores it.
double depth_mm(int u, int v) {
    return std::round((560 + 2.0 * u - v) / kDepthScale) * kDepthScale;
}
Vec3 back_project(int u, int v) {
    const double z = depth_mm(u, v);
    return {(u + 0.5 - kCx) / kF * z, (v + 0.5 - kCy) / kF * z, z};
}
Vec3 nocs_of(int u, int v) {
    return (back_project(u, v) - kT) / kDiagonal + Vec3::Constant(0.5);
}

using Region = std::function<bool(int u, int v)>;
bool block(int u, int v, int u0, int v0, int w, int h) {
    return u >= u0 && u < u0 + w && v >= v0 && v < v0 + h;
}

struct Case {
    const char* name;
    Region mask;
    const char* prediction;  // "npy", "png", "exr", "nan", "small", "zero", "none"
    const char* status;      // expected status of the nocs method ("ok" or its start)
    const char* pca_status;  // expected status of the pca method
};

const Region kGood = [](int u, int v) { return block(u, v, 2, 2, 8, 8); };
const Region kGood2 = [](int u, int v) { return block(u, v, 2, 12, 8, 8); };
const std::vector<Case> kCases = {
    {"good, npy", kGood, "npy", "ok", "ok"},
    {"good, png", kGood2, "png", "ok", "ok"},
    {"good, exr", kGood, "exr", "ok", "ok"},
    {"empty mask", [](int, int) { return false; }, "npy", "empty mask_visib", "empty mask_visib"},
    {"two points", [](int u, int v) { return v == 2 && (u == 12 || u == 13); }, "npy",
     "fewer than 3 points with depth and NOCS (2)", "fewer than 3 points (2)"},
    // Along v = 2u − 20 the plane's depth is constant (580 mm): a line in space.
    {"collinear", [](int u, int v) { return u >= 12 && u < 18 && v == 2 * u - 20; }, "npy",
     "all points are collinear", "all points are collinear"},
    {"no depth", [](int u, int v) { return block(u, v, 30, 2, 6, 6); }, "npy",
     "no depth under mask_visib (36 pixels)", "no depth under mask_visib (36 pixels)"},
    {"nan", kGood2, "nan", "the NOCS holds 1 non-finite values under mask_visib", "ok"},
    {"wrong size", kGood2, "small", "the NOCS map is 20x15 with 3 channels", "ok"},
    {"zero nocs", kGood2, "zero", "no NOCS under mask_visib (64 pixels with depth)", "ok"},
    {"no file", kGood2, "none", "no prediction", "ok"},
};

// Depth everywhere but in the "no depth" block (u 30..35, v 2..7).
bool has_depth(int u, int v) {
    return !block(u, v, 30, 2, 6, 6);
}

class EstimateCli : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = make_temp_dir("estimate_cli");
        const fs::path scene = fs::path(root_) / "ds" / "000001";
        for (const char* f : {"depth", "mask_visib", "nocs"}) fs::create_directories(scene / f);
        const fs::path pred = fs::path(root_) / "pred" / "000001" / "nocs";
        fs::create_directories(pred);

        std::vector<float> depth(kW * kH, 0);
        for (int v = 0; v < kH; ++v)
            for (int u = 0; u < kW; ++u)
                if (has_depth(u, v)) depth[v * kW + u] = float(depth_mm(u, v));
        write_depth_png((scene / "depth/000000.png").string(),
                        depth_mm_to_png(depth, kW, kH, kDepthScale));
        SceneCamera camera;
        camera.K << kF, 0, kCx, 0, kF, kCy, 0, 0, 1;
        camera.depth_scale = kDepthScale;
        write_scene_camera((scene / "scene_camera.json").string(), {{0, camera}});
        std::vector<SceneGtInstance> gt(kCases.size());
        for (SceneGtInstance& g : gt) g.obj_id = 1, g.cam_from_model.t = kT;
        write_scene_gt((scene / "scene_gt.json").string(), {{0, gt}});
        write_text(root_ + "/ds/objects.json", R"({"1": {"category": "plane", "name": "p"}})");

        for (std::size_t g = 0; g < kCases.size(); ++g) {
            const Case& c = kCases[g];
            char stem[32];
            std::snprintf(stem, sizeof stem, "000000_%06zu", g);
            MaskImage mask{kW, kH, 1, std::vector<std::uint8_t>(kW * kH, 0)};
            std::vector<float> nocs(kW * kH * 3, 0.0f);
            for (int v = 0; v < kH; ++v)
                for (int u = 0; u < kW; ++u) {
                    if (!c.mask(u, v)) continue;
                    mask.at(u, v) = 255;
                    const Vec3 n = nocs_of(u, v);
                    for (int k = 0; k < 3; ++k) nocs[(v * kW + u) * 3 + k] = float(n[k]);
                }
            write_mask_png((scene / "mask_visib" / (std::string(stem) + ".png")).string(), mask);
            const std::string p = (pred / stem).string();
            const std::string kind = c.prediction;
            if (kind == "npy") write_npy(p + ".npy", {kH, kW, 3}, nocs);
            if (kind == "exr" || kind == "nan") {
                if (kind == "nan") nocs[(13 * kW + 4) * 3 + 1] = NAN;  // pixel (4, 13), under it
                write_image_file(p + ".exr", Image<float>{kW, kH, 3, nocs}, "openexr", "zip",
                                 "NOCS EXR");
            }
            if (kind == "png") {
                NocsMap map{kW, kH, {}, {}};
                for (int i = 0; i < kW * kH; ++i) {
                    map.nocs.emplace_back(nocs[3 * i], nocs[3 * i + 1], nocs[3 * i + 2]);
                    map.visible.push_back(nocs[3 * i] != 0);
                }
                write_nocs_png(p + ".png", map);
            }
            if (kind == "small") write_npy(p + ".npy", {15, 20, 3}, std::vector<float>(900, 0.5f));
            if (kind == "zero")
                write_npy(p + ".npy", {kH, kW, 3}, std::vector<float>(kW * kH * 3, 0));
        }
    }
    void TearDown() override {
        if (!getenv("OV9D_KEEP")) fs::remove_all(root_);
    }

    std::string root_;
};

TEST_F(EstimateCli, EveryDegenerateInputGetsItsOwnStatusAndTheGoodOnesTheirPose) {
    const CliResult r = run_ov9d("estimate --dataset '" + root_ + "/ds' --nocs '" + root_ +
                                 "/pred' --out '" + root_ + "/p.json'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("11 instances, 3 posed, 8 failed"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 × all points are collinear"), std::string::npos) << r.out;
    const PredictionsFile file = read_predictions_json(root_ + "/p.json");
    ASSERT_EQ(file.predictions.size(), kCases.size());
    const Json raw = read_json(root_ + "/p.json");
    for (std::size_t g = 0; g < kCases.size(); ++g) {
        const Prediction& p = file.predictions[g];
        SCOPED_TRACE(kCases[g].name);
        EXPECT_EQ(p.gt_index, int(g));
        EXPECT_EQ(p.category, "plane");
        EXPECT_EQ(p.fit.status.rfind(kCases[g].status, 0), 0u) << p.fit.status;
        if (p.fit.ok) {
            // The plane's own pose: R = I, t = (0, 0, 600), to the NOCS's quantisation.
            EXPECT_LT(rotation_angle(p.fit.pose.R) * 180 / M_PI, 0.01);
            EXPECT_LT((p.fit.pose.t - kT).norm(), 0.01);
            EXPECT_EQ(p.fit.score, 1.0);
            EXPECT_EQ(p.fit.points, 64);
        } else {
            // No pose at all, rather than a silent identity.
            EXPECT_TRUE(raw["predictions"][g]["R"].is_null());
            EXPECT_TRUE(raw["predictions"][g]["t"].is_null());
            EXPECT_EQ(p.fit.score, 0.0);
        }
    }
    // Numeric scenes: BOP's results CSV beside it, the 3 posed instances.
    const std::string csv = [&] {
        std::ifstream in(root_ + "/p.csv");
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }();
    EXPECT_EQ(csv.rfind("scene_id,im_id,obj_id,score,R,t,time\n1,0,1,1.0,", 0), 0u) << csv;
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
}

TEST_F(EstimateCli, PcaUsesOnlyMasksAndDepth) {
    const CliResult r =
        run_ov9d("estimate --dataset '" + root_ + "/ds' --method pca --out '" + root_ + "/p.json'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const PredictionsFile file = read_predictions_json(root_ + "/p.json");
    EXPECT_EQ(file.method, "pca");
    ASSERT_EQ(file.predictions.size(), kCases.size());
    for (std::size_t g = 0; g < kCases.size(); ++g) {
        SCOPED_TRACE(kCases[g].name);
        EXPECT_EQ(file.predictions[g].fit.status.rfind(kCases[g].pca_status, 0), 0u)
            << file.predictions[g].fit.status;
    }
}

TEST_F(EstimateCli, BadInputIsOneErrorLineAndNoOutput) {
    struct Bad {
        std::string args, message;
    };
    const std::string out = " --out '" + root_ + "/p.json'";
    const std::vector<Bad> bad = {
        {"estimate --dataset '" + root_ + "/nowhere'" + out, "no scene folders"},
        {"estimate --dataset '" + root_ + "/ds' --nocs '" + root_ + "/nopred'" + out,
         "the NOCS predictions folder does not exist"},
        {"estimate --dataset '" + root_ + "/ds' --method pca --noise 0.1" + out,
         "--nocs, --noise and --outliers apply to --method nocs"},
        {"estimate --dataset '" + root_ + "/ds' --method umeyama" + out, "umeyama"},
    };
    for (const Bad& b : bad) {
        const CliResult r = run_ov9d(b.args);
        EXPECT_NE(r.exit_code, 0) << b.args;
        EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(root_ + "/p.json")) << b.args;
    }
    write_text(root_ + "/ds/000001/scene_gt.json", R"({"0": [{"obj_id": 1}]})");
    const CliResult r = run_ov9d("estimate --dataset '" + root_ + "/ds'" + out);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("error: " + root_ + "/ds/000001/scene_gt.json"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(root_ + "/p.json"));
}

}  // namespace
}  // namespace ov9d::test
