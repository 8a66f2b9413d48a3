// `ov9d estimate` end to end on a hand-made scene whose every number is worked out here: one
// 40×30 image (fx = fy = 100, cx = 20, cy = 15) of a tilted plane of depth, and one instance per
// case — a good one with its predicted NOCS as .npy, .png and .exr, and every degenerate input
// the issue lists, each of which must give its own reason and text, never a crash or an
// identity pose.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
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

// The reason and its text; {root}, {pred} and {mask} stand for the run's folder and the
// instance's files, and a trailing "…" asks only for the start (the rest is a library's message
// or a sample count).
struct Expected {
    FitStatus status;
    const char* detail;
};

struct Case {
    const char* name;
    Region mask;
    // "npy", "png", "exr", "nan", "small", "zero", "none", "flat" (a 2-D .npy), "obtuse" (a
    // triangle that no similarity maps onto the mask's)
    const char* prediction;
    const char* mask_file;  // "png", "none" (no file), "small" (20×15)
    Expected nocs;          // of the nocs method
    Expected pca;           // of the pca method
};

const Region kGood = [](int u, int v) { return block(u, v, 2, 2, 8, 8); };
const Region kGood2 = [](int u, int v) { return block(u, v, 2, 12, 8, 8); };
const Expected kOk = {FitStatus::Ok, ""};
const std::vector<Case> kCases = {
    {"good, npy", kGood, "npy", "png", kOk, kOk},
    {"good, png", kGood2, "png", "png", kOk, kOk},
    {"good, exr", kGood, "exr", "png", kOk, kOk},
    {"empty mask",
     [](int, int) { return false; },
     "npy",
     "png",
     {FitStatus::EmptyMask, "empty mask_visib (the object is not visible)"},
     {FitStatus::EmptyMask, "empty mask_visib (the object is not visible)"}},
    {"two points",
     [](int u, int v) { return v == 2 && (u == 12 || u == 13); },
     "npy",
     "png",
     {FitStatus::TooFewPoints, "fewer than 3 points with depth and NOCS (2)"},
     {FitStatus::TooFewPoints, "fewer than 3 points (2)"}},
    // Along v = 2u − 20 the plane's depth is constant (580 mm): a line in space.
    {"collinear",
     [](int u, int v) { return u >= 12 && u < 18 && v == 2 * u - 20; },
     "npy",
     "png",
     {FitStatus::DegeneratePoints, "all points are collinear"},
     {FitStatus::DegeneratePoints, "all points are collinear"}},
    {"no depth",
     [](int u, int v) { return block(u, v, 30, 2, 6, 6); },
     "npy",
     "png",
     {FitStatus::NoDepth, "no depth under mask_visib (36 pixels)"},
     {FitStatus::NoDepth, "no depth under mask_visib (36 pixels)"}},
    {"nan",
     kGood2,
     "nan",
     "png",
     {FitStatus::NonfiniteNocs, "the NOCS holds 1 non-finite values under mask_visib"},
     kOk},
    {"wrong size",
     kGood2,
     "small",
     "png",
     {FitStatus::BadPrediction,
      "the NOCS map is 20x15 with 3 channels, the depth image 40x30 (3 channels needed)"},
     kOk},
    {"zero nocs",
     kGood2,
     "zero",
     "png",
     {FitStatus::NoNocs, "no NOCS under mask_visib (64 pixels with depth)"},
     kOk},
    {"no file",
     kGood2,
     "none",
     "png",
     {FitStatus::NoPredictionFile, "no prediction {pred}.{png,exr,npy}"},
     kOk},
    // Another pixel count, the same reason: one line of the command's summary.
    {"no depth, fewer pixels",
     [](int u, int v) { return block(u, v, 31, 3, 3, 3); },
     "npy",
     "png",
     {FitStatus::NoDepth, "no depth under mask_visib (9 pixels)"},
     {FitStatus::NoDepth, "no depth under mask_visib (9 pixels)"}},
    {"2-D npy",
     kGood2,
     "flat",
     "png",
     {FitStatus::BadPrediction, "{pred}.npy: a NOCS prediction must be an H×W×3 array"},
     kOk},
    {"no mask file",
     kGood,
     "npy",
     "none",
     {FitStatus::UnreadableImage, "{mask}: cannot read…"},
     {FitStatus::UnreadableImage, "{mask}: cannot read…"}},
    {"mask of another size",
     kGood,
     "npy",
     "small",
     {FitStatus::ImageSizeMismatch, "mask_visib is 20x15, the depth image 40x30"},
     {FitStatus::ImageSizeMismatch, "mask_visib is 20x15, the depth image 40x30"}},
    // Three pixels (a right angle in space) given the NOCS of a flat, obtuse triangle: every
    // similarity leaves a point farther than the inlier threshold (5% of ~9 mm).
    {"no consensus",
     [](int u, int v) { return block(u, v, 20, 2, 2, 2) && !(u == 21 && v == 3); },
     "obtuse",
     "png",
     {FitStatus::NoConsensus, "RANSAC found no model with 3 inliers in …"},
     kOk},
};

// Depth everywhere but in the "no depth" block (u 30..35, v 2..7).
bool has_depth(int u, int v) {
    return !block(u, v, 30, 2, 6, 6);
}

// The NOCS of the "obtuse" case: zero but at its three pixels.
std::vector<float> obtuse_nocs() {
    std::vector<float> nocs(kW * kH * 3, 0.0f);
    const float at[3][5] = {
        {20, 2, 0.1f, 0.5f, 0.5f}, {21, 2, 0.9f, 0.5f, 0.5f}, {20, 3, 0.5f, 0.6f, 0.5f}};
    for (const auto& [u, v, x, y, z] : at) {
        float* n = &nocs[(int(v) * kW + int(u)) * 3];
        n[0] = x, n[1] = y, n[2] = z;
    }
    return nocs;
}

void write_prediction(const std::string& kind, const std::string& p, std::vector<float> nocs) {
    if (kind == "npy") write_npy(p + ".npy", {kH, kW, 3}, nocs);
    if (kind == "exr" || kind == "nan") {
        if (kind == "nan") nocs[(13 * kW + 4) * 3 + 1] = NAN;  // pixel (4, 13), under it
        write_image_file(p + ".exr", Image<float>{kW, kH, 3, nocs}, "openexr", "zip", "NOCS EXR");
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
    if (kind == "zero") write_npy(p + ".npy", {kH, kW, 3}, std::vector<float>(kW * kH * 3, 0));
    if (kind == "flat") write_npy(p + ".npy", {kH, kW}, std::vector<float>(kW * kH, 0.5f));
    if (kind == "obtuse") write_npy(p + ".npy", {kH, kW, 3}, obtuse_nocs());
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
            const std::string mask_path = (scene / "mask_visib" / stem).string() + ".png";
            if (std::string(c.mask_file) == "png") write_mask_png(mask_path, mask);
            if (std::string(c.mask_file) == "small")
                write_mask_png(mask_path, {20, 15, 1, std::vector<std::uint8_t>(300, 255)});
            write_prediction(c.prediction, (pred / stem).string(), std::move(nocs));
        }
    }
    void TearDown() override {
        if (!getenv("OV9D_KEEP")) fs::remove_all(root_);
    }

    // The prediction's reason and text are the expected ones (placeholders filled in).
    void expect_status(const Prediction& p, const Expected& expected) const {
        char stem[32];
        std::snprintf(stem, sizeof stem, "000000_%06d", p.gt_index);
        std::string detail = expected.detail;
        const std::pair<std::string, std::string> files[] = {
            {"{pred}", root_ + "/pred/000001/nocs/" + stem},
            {"{mask}", root_ + "/ds/000001/mask_visib/" + stem + ".png"},
            {"{root}", root_}};
        for (const auto& [name, path] : files)
            if (const std::size_t at = detail.find(name); at != std::string::npos)
                detail.replace(at, name.size(), path);
        EXPECT_EQ(std::string(fit_status_name(p.fit.status)), fit_status_name(expected.status));
        const std::string ellipsis = "…";
        if (detail.size() > ellipsis.size() &&
            detail.compare(detail.size() - ellipsis.size(), ellipsis.size(), ellipsis) == 0) {
            detail.resize(detail.size() - ellipsis.size());
            EXPECT_EQ(p.fit.detail.rfind(detail, 0), 0u) << p.fit.detail << " / " << detail;
        } else {
            EXPECT_EQ(p.fit.detail, detail);
        }
    }

    std::string root_;
};

// The lines of the command's count per reason ("  N × name (first: …)").
std::vector<std::string> reason_lines(const std::string& out) {
    std::vector<std::string> lines;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
        if (line.find(" × ") != std::string::npos) lines.push_back(line);
    return lines;
}

TEST_F(EstimateCli, EveryDegenerateInputGetsItsOwnReasonAndTheGoodOnesTheirPose) {
    const CliResult r = run_ov9d("estimate --dataset '" + root_ + "/ds' --nocs '" + root_ +
                                 "/pred' --out '" + root_ + "/p.json'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("16 instances, 3 posed, 13 failed"), std::string::npos) << r.out;
    // One line per reason, whatever the pixel counts of its instances.
    EXPECT_EQ(reason_lines(r.out).size(), 11u) << r.out;
    EXPECT_NE(r.out.find("  2 × no_depth (first: no depth under mask_visib (36 pixels))\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("  2 × bad_prediction (first: the NOCS map is 20x15"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("  1 × degenerate_points (first: all points are collinear)\n"),
              std::string::npos)
        << r.out;
    const PredictionsFile file = read_predictions_json(root_ + "/p.json");
    ASSERT_EQ(file.predictions.size(), kCases.size());
    const Json raw = read_json(root_ + "/p.json");
    for (std::size_t g = 0; g < kCases.size(); ++g) {
        const Prediction& p = file.predictions[g];
        SCOPED_TRACE(kCases[g].name);
        EXPECT_EQ(p.gt_index, int(g));
        EXPECT_EQ(p.category, "plane");
        expect_status(p, kCases[g].nocs);
        // The file holds the reason's name, and its text beside it.
        EXPECT_EQ(raw["predictions"][g]["status"], fit_status_name(kCases[g].nocs.status));
        EXPECT_EQ(raw["predictions"][g]["detail"], p.fit.detail);
        if (p.fit.ok()) {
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
    EXPECT_NE(r.out.find("16 instances, 9 posed, 7 failed"), std::string::npos) << r.out;
    const PredictionsFile file = read_predictions_json(root_ + "/p.json");
    EXPECT_EQ(file.method, "pca");
    ASSERT_EQ(file.predictions.size(), kCases.size());
    for (std::size_t g = 0; g < kCases.size(); ++g) {
        SCOPED_TRACE(kCases[g].name);
        expect_status(file.predictions[g], kCases[g].pca);
    }
}

TEST_F(EstimateCli, OracleWithoutTheDatasetsNocsMapsIsAnUnreadableImage) {
    // The fixture writes no nocs/000000.png: every instance of the image lacks its NOCS.
    const CliResult r =
        run_ov9d("estimate --dataset '" + root_ + "/ds' --nocs gt --out '" + root_ + "/p.json'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> lines = reason_lines(r.out);
    ASSERT_EQ(lines.size(), 1u) << r.out;
    EXPECT_EQ(lines[0].rfind("  16 × unreadable_image (first: " + root_ +
                                 "/ds/000001/nocs/000000.png: cannot read",
                             0),
              0u)
        << lines[0];
    for (const Prediction& p : read_predictions_json(root_ + "/p.json").predictions)
        expect_status(
            p, {FitStatus::UnreadableImage, "{root}/ds/000001/nocs/000000.png: cannot read…"});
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
