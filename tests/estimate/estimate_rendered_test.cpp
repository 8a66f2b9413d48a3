// The estimators on rendered data: the bundled example objects rendered by `ov9d render single`
// at the OO3D-9D camera (640×480, YCB-V intrinsics), then posed from their depth, visible masks
// and NOCS maps, and compared with the scene_gt.json poses and models_info.json sizes that made
// the images.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "../cli/run_cli.h"
#include "ov9d/estimate/estimate_dataset.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;

constexpr double kRadToDeg = 180.0 / M_PI;

// 3 views of each example at the demo's camera; one sample per pixel (RGB is not looked at).
const char* const kRecipe =
    R"({"views": 3, "camera": {"preset": "ycbv", "width": 640, "height": 480}, "spp": 1,
        "rgb": "png", "seed": 11})";

class RenderedExamples : public ::testing::Test {
  public:
    static void SetUpTestSuite() {
        root_ = new std::string(make_temp_dir("estimate_rendered"));
        write_text(*root_ + "/recipe.json", kRecipe);
        const std::string src = OV9D_SOURCE_DIR;
        const CliResult r = run_ov9d(
            "render single --objects '" + src + "/examples/objects' --annotations '" + src +
            "/annotations' --recipe '" + *root_ + "/recipe.json' --out '" + *root_ + "/ds'");
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    static void TearDownTestSuite() {
        fs::remove_all(*root_);
        delete root_;
    }
    static std::string dataset() { return *root_ + "/ds"; }

    // The ground truth of every instance, keyed by (scene, im_id, gt_index).
    struct Truth {
        RigidTransform cam_from_model;
        Vec3 size;
    };
    static std::map<std::tuple<std::string, int, int>, Truth> truths() {
        const ModelsInfo models = read_models_info(dataset() + "/models/models_info.json");
        std::map<std::tuple<std::string, int, int>, Truth> out;
        for (const auto& [split, scene] : list_scene_dirs(dataset())) {
            const SceneGt gt =
                read_scene_gt(dataset() + "/" + split + "/" + scene + "/scene_gt.json");
            for (const auto& [im, instances] : gt)
                for (std::size_t g = 0; g < instances.size(); ++g)
                    out[{scene, im, int(g)}] = {instances[g].cam_from_model,
                                                models.at(instances[g].obj_id).bbox_size_mm};
        }
        return out;
    }

    static std::string* root_;
};
std::string* RenderedExamples::root_ = nullptr;

struct Errors {
    double max_rot_deg = 0, max_t_mm = 0, max_size_rel = 0, max_scale_rel = 0;
    int instances = 0;
};

Errors errors_of(
    const EstimateReport& report,
    const std::map<std::tuple<std::string, int, int>, RenderedExamples::Truth>& truth) {
    Errors e;
    for (const Prediction& p : report.file.predictions) {
        EXPECT_TRUE(p.fit.ok()) << p.scene << " im " << p.im_id << ": " << p.fit.detail;
        if (!p.fit.ok()) continue;
        const auto& t = truth.at({p.scene, p.im_id, p.gt_index});
        ++e.instances;
        e.max_rot_deg =
            std::max(e.max_rot_deg,
                     kRadToDeg * rotation_angle(t.cam_from_model.R.transpose() * p.fit.pose.R));
        e.max_t_mm = std::max(e.max_t_mm, (p.fit.pose.t - t.cam_from_model.t).norm());
        e.max_scale_rel =
            std::max(e.max_scale_rel, std::abs(p.fit.nocs_scale_mm / t.size.norm() - 1.0));
        for (int k = 0; k < 3; ++k)
            e.max_size_rel =
                std::max(e.max_size_rel, std::abs(p.fit.pose.size[k] / t.size[k] - 1.0));
    }
    return e;
}

// The errors in the test's XML report (--gtest_output=xml), as README quotes them.
void record(const std::string& prefix, const Errors& e) {
    auto put = [&](const char* name, double value) {
        char text[32];
        std::snprintf(text, sizeof text, "%.4f", value);
        ::testing::Test::RecordProperty(prefix + "_" + name, text);
    };
    put("max_rotation_deg", e.max_rot_deg);
    put("max_translation_mm", e.max_t_mm);
    put("max_diagonal_percent", 100 * e.max_scale_rel);
    put("max_extent_percent", 100 * e.max_size_rel);
}

TEST_F(RenderedExamples, OracleNocsRecoversThePoseAndSize) {
    EstimateJob job;
    job.dataset = dataset();
    const EstimateReport report = estimate_dataset(job);
    ASSERT_EQ(report.instances, 12);
    EXPECT_EQ(report.ok, 12);
    const Errors e = errors_of(report, truths());
    EXPECT_EQ(e.instances, 12);
    record("oracle", e);
    // Measured 0.0009°, 0.0007 mm: only the NOCS's 16-bit quantisation and the depth's 0.1 mm
    // steps are left. The bounds keep a margin of about half of that.
    EXPECT_LT(e.max_rot_deg, 0.0015);
    EXPECT_LT(e.max_t_mm, 0.0012);
    // The diagonal (the NOCS scale) is exact (measured 0.0005%); each extent is as exact as the
    // view shows that extreme: one seen edge-on is missed by up to a pixel's footprint (~1 mm at
    // 1 m here; measured 0.63%).
    EXPECT_LT(e.max_scale_rel, 0.000008);
    EXPECT_LT(e.max_size_rel, 0.0075);
}

TEST_F(RenderedExamples, NoisyOracleWithOutliersStaysWithinAFractionOfADegreeAndAMillimetre) {
    EstimateJob job;
    job.dataset = dataset();
    job.noise_sigma = 0.01;
    job.outlier_fraction = 0.3;
    const EstimateReport report = estimate_dataset(job);
    ASSERT_EQ(report.instances, 12);
    const Errors e = errors_of(report, truths());
    EXPECT_EQ(e.instances, 12);
    record("noisy", e);
    // Measured 0.20°, 0.53 mm, diagonal 0.84%, extents 0.77%; bounds about 1.5× those.
    EXPECT_LT(e.max_rot_deg, 0.3);
    EXPECT_LT(e.max_t_mm, 0.8);
    EXPECT_LT(e.max_scale_rel, 0.012);
    EXPECT_LT(e.max_size_rel, 0.011);
    // And the noise is there: a hundred times the oracle's errors.
    EXPECT_GT(e.max_rot_deg, 0.1);
    EXPECT_GT(e.max_t_mm, 0.1);
    for (const Prediction& p : report.file.predictions) {
        // 30 % replaced, a few more lost to noise beyond the threshold.
        EXPECT_NEAR(p.fit.score, 0.7, 0.05) << p.scene << " im " << p.im_id;
    }
}

TEST_F(RenderedExamples, SameSeedSameBytesWhateverTheThreadCount) {
    EstimateJob job;
    job.dataset = dataset();
    job.noise_sigma = 0.01;
    job.outlier_fraction = 0.3;
    job.seed = 4;
    auto text = [&](int threads) {
        job.threads = threads;
        EstimateReport r = estimate_dataset(job);
        for (Prediction& p : r.file.predictions) p.time_s = 0;  // the one measured value
        return predictions_json_text(r.file);
    };
    const std::string one = text(1);
    EXPECT_EQ(one, text(2));
    job.seed = 5;
    EXPECT_NE(one, text(2));
}

TEST_F(RenderedExamples, PcaPosesEveryInstanceNearItsTruth) {
    EstimateJob job;
    job.dataset = dataset();
    job.method = EstimateMethod::Pca;
    const EstimateReport report = estimate_dataset(job);
    ASSERT_EQ(report.instances, 12);
    EXPECT_EQ(report.ok, 12);
    const auto truth = truths();
    for (const Prediction& p : report.file.predictions) {
        const auto& t = truth.at({p.scene, p.im_id, p.gt_index});
        // The visible half of an object: its box centre lies between the surface and the true
        // centre, so within half the object's diagonal of it; the box is no larger than the
        // object's own.
        EXPECT_LT((p.fit.pose.t - t.cam_from_model.t).norm(), 0.5 * t.size.norm()) << p.scene;
        EXPECT_LT(p.fit.pose.size.norm(), 1.01 * t.size.norm()) << p.scene;
        EXPECT_TRUE(is_rotation(p.fit.pose.R, 1e-9));
        EXPECT_GT(p.fit.pose.R.determinant(), 0);
    }
}

}  // namespace
}  // namespace ov9d::test
