// `ov9d eval` end to end: the bundled examples rendered small, predictions made from their own
// ground truth (100% everywhere, in every IoU mode and with --compat nocs), the estimator's
// oracle run scored the same way, and bad input refused with one error line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../cli/run_cli.h"
#include "ov9d/eval/pose_overlay.h"
#include "ov9d/eval/symmetry_model.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/image_file.h"
#include "ov9d/io/nocs_source.h"
#include "ov9d/io/predictions.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;

class EvalCli : public ::testing::Test {
  public:
    static void SetUpTestSuite() {
        root_ = new std::string(make_temp_dir("eval_cli"));
        write_text(*root_ + "/recipe.json",
                   R"({"views": 4, "camera": {"width": 96, "height": 72}, "spp": 1, "seed": 2})");
        const std::string src = OV9D_SOURCE_DIR;
        const CliResult r = run_ov9d("render single --objects '" + src + "/examples/objects' " +
                                     "--annotations '" + src + "/annotations' --recipe '" + *root_ +
                                     "/recipe.json' --out '" + *root_ + "/ds'");
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    static void TearDownTestSuite() {
        fs::remove_all(*root_);
        delete root_;
    }
    static std::string ds() { return *root_ + "/ds"; }
    static std::string root() { return *root_; }

    // predictions.json holding the ground truth, turned by 0.001° about x: exact for every
    // threshold, but not bit-equal, where utils.py's unclipped arccos would give NaN.
    static std::string write_truth_predictions() {
        const ModelsInfo models = read_models_info(ds() + "/models/models_info.json");
        PredictionsFile f;
        f.method = "truth";
        for (const auto& [split, scene] : list_scene_dirs(ds()))
            for (const auto& [im, gts] :
                 read_scene_gt(ds() + "/" + split + "/" + scene + "/scene_gt.json"))
                for (std::size_t g = 0; g < gts.size(); ++g) {
                    Prediction p;
                    p.split = split;
                    p.scene = scene;
                    p.im_id = im;
                    p.gt_index = int(g);
                    p.obj_id = gts[g].obj_id;
                    p.fit = InstanceFit::success();
                    p.fit.score = 1;
                    p.fit.pose.R =
                        gts[g].cam_from_model.R * axis_angle(Vec3::UnitX(), 1e-3 * M_PI / 180);
                    p.fit.pose.t = gts[g].cam_from_model.t;
                    p.fit.pose.size = models.at(p.obj_id).bbox_size_mm;
                    f.predictions.push_back(p);
                }
        const std::string path = root() + "/truth.json";
        write_predictions_json(path, f);
        return path;
    }

  private:
    static std::string* root_;
};
std::string* EvalCli::root_ = nullptr;

void expect_all_one(const Json& values, const std::string& where) {
    for (const auto& [name, v] : values.items()) {
        if (name == "instances" || name == "posed" || name.find("rotation") != std::string::npos ||
            name.find("translation") != std::string::npos || name == "mean_iou")
            continue;
        ASSERT_TRUE(v.is_number()) << where << " " << name;
        EXPECT_NEAR(v.get<double>(), 1.0, 1e-9) << where << " " << name;
    }
}

TEST_F(EvalCli, TheGroundTruthScoresOneHundredPercentEverywhere) {
    const std::string pred = write_truth_predictions();
    for (const std::string iou : {"oriented", "aabb"}) {
        const std::string out = root() + "/report_" + iou;
        const CliResult r = run_ov9d("eval --dataset '" + ds() + "' --pred '" + pred + "' --out '" +
                                     out + "' --iou " + iou + " --compat nocs");
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_NE(r.out.find("| **mean** | 16 | 100.0 | 100.0 | 100.0 | 100.0 | 100.0 | 100.0 | "
                             "100.0 | 100.0 | 100.0 | 100.0 |"),
                  std::string::npos)
            << r.out;
        const Json report = read_json(out + "/report.json");
        EXPECT_EQ(report["instances"], 16);
        EXPECT_EQ(report["posed"], 16);
        expect_all_one(report["overall"], iou + " overall");
        for (const auto& [c, m] : report["categories"].items()) expect_all_one(m, c);
        for (const auto& [cls, block] : report["symmetry_classes"].items())
            expect_all_one(block["mean"], cls);
        EXPECT_NEAR(report["compat_nocs"]["mean"]["iou_ap"]["IoU75"].get<double>(), 1.0, 1e-9);
        EXPECT_NEAR(report["compat_nocs"]["mean"]["pose_ap"]["5°5cm"].get<double>(), 1.0, 1e-9);
        // The curves: precision 1 from threshold 0 on, as pictures too.
        EXPECT_EQ(report["curves"]["can"]["rotation_precision"][0], 0.0);  // 0.001° > 0°
        EXPECT_EQ(report["curves"]["can"]["rotation_precision"][1], 1.0);  // ≤ 0.5°
        const Image<std::uint8_t> png =
            read_image_file<std::uint8_t>(out + "/curves.png", "png", 3, "curves");
        EXPECT_GT(png.width, 1000);
        std::ifstream svg(out + "/curves.svg");
        std::stringstream ss;
        ss << svg.rdbuf();
        EXPECT_NE(ss.str().find("<svg"), std::string::npos);
        EXPECT_NE(ss.str().find(">teapot</text>"), std::string::npos);
        std::ifstream csv(out + "/instances.csv");
        std::string header;
        std::getline(csv, header);
        EXPECT_EQ(header,
                  "split,scene,im_id,gt_index,obj_id,category,symmetry,status,rotation_deg,"
                  "translation_cm,iou");
    }
}

TEST_F(EvalCli, ScoresTheEstimatorsOracleAndCountsMissingPredictions) {
    const CliResult est =
        run_ov9d("estimate --dataset '" + ds() + "' --out '" + root() + "/o.json'");
    ASSERT_EQ(est.exit_code, 0) << est.err;
    // Drop one prediction: it counts as a miss, "no prediction".
    Json j = read_json(root() + "/o.json");
    j["predictions"].erase(j["predictions"].begin());
    write_text(root() + "/o_minus.json", j.dump());
    const CliResult r = run_ov9d("eval --dataset '" + ds() + "' --pred '" + root() +
                                 "/o_minus.json' --out '" + root() + "/rep'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Json report = read_json(root() + "/rep/report.json");
    EXPECT_EQ(report["posed"], 15);
    EXPECT_EQ(report["failures"]["no prediction"], 1);
    // The oracle's poses are exact: only the missing one fails 5°2cm, in its category of 4.
    EXPECT_NEAR(report["overall"]["5°2cm"].get<double>(), (3 * 1.0 + 0.75) / 4, 1e-9);
}

// A file's text.
std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// `path`'s predictions as another tool writes them: no "split" key (nor ov9d's own extras).
void write_without_split(const std::string& path, const std::string& out) {
    Json j = read_json(path);
    for (Json& p : j["predictions"])
        for (const char* key : {"split", "category", "detail", "points", "inliers", "time_s"})
            p.erase(key);
    write_text(out, j.dump());
}

TEST_F(EvalCli, PredictionsWithoutSplitMatchByTheirUniqueSceneName) {
    const std::string with = root() + "/pca_split.json", without = root() + "/pca_nosplit.json";
    const CliResult est =
        run_ov9d("estimate --dataset '" + ds() + "' --method pca --out '" + with + "'");
    ASSERT_EQ(est.exit_code, 0) << est.err;
    write_without_split(with, without);
    ASSERT_EQ(read_text(without).find("\"split\""), std::string::npos);
    for (const std::string& p : {with, without}) {
        const CliResult r = run_ov9d("eval --dataset '" + ds() + "' --pred '" + p + "' --out '" +
                                     p + ".report' --compat nocs");
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    Json a = read_json(with + ".report/report.json"),
         b = read_json(without + ".report/report.json");
    // Every instance found, not "no prediction" for all 16 and 0 everywhere.
    EXPECT_EQ(b["posed"], 16);
    EXPECT_EQ(b["failures"], Json::object());
    EXPECT_EQ(b["unmatched_predictions"], 0);
    EXPECT_GT(b["overall"]["IoU25"].get<double>(), 0.5);
    // The same report, but for the file it names.
    a.erase("predictions");
    b.erase("predictions");
    EXPECT_EQ(a.dump(2), b.dump(2));
    EXPECT_EQ(read_text(with + ".report/report.md"), read_text(without + ".report/report.md"));
    EXPECT_EQ(read_text(with + ".report/instances.csv"),
              read_text(without + ".report/instances.csv"));
}

TEST_F(EvalCli, PredictionsWithoutSplitAreRefusedWhenTheirSceneNameIsInTwoSplits) {
    // The dataset again, with one scene also under test/.
    const std::string twice = root() + "/ds_twice";
    fs::copy(ds(), twice, fs::copy_options::recursive);
    fs::create_directories(twice + "/test");
    fs::copy(twice + "/train/can_001_000", twice + "/test/can_001_000",
             fs::copy_options::recursive);
    const std::string pred = root() + "/truth_nosplit.json";
    write_without_split(write_truth_predictions(), pred);
    const std::string out = root() + "/twice_report";
    const CliResult r =
        run_ov9d("eval --dataset '" + twice + "' --pred '" + pred + "' --out '" + out + "'");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("error: " + pred +
                         ": a prediction names scene 'can_001_000' without a "
                         "split, and the dataset has that scene in splits 'test', 'train'"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out + "/report.json"));
    // With their split the same predictions are scored, the test/ copy counted as missing.
    const CliResult ok = run_ov9d("eval --dataset '" + twice + "' --pred '" +
                                  write_truth_predictions() + "' --out '" + out + "'");
    ASSERT_EQ(ok.exit_code, 0) << ok.err;
    const Json report = read_json(out + "/report.json");
    EXPECT_EQ(report["posed"], 16);
    EXPECT_EQ(report["instances"], 20);
    EXPECT_EQ(report["failures"]["no prediction"], 4);
}

TEST_F(EvalCli, BadInputIsOneErrorLine) {
    const std::string out = " --out '" + root() + "/bad'";
    CliResult r = run_ov9d("eval --dataset '" + ds() + "' --pred '" + root() + "/none.json'" + out);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("error: " + root() + "/none.json"), std::string::npos) << r.err;
    write_text(root() + "/broken.json", R"({"predictions": [{"scene": "x"}]})");
    r = run_ov9d("eval --dataset '" + ds() + "' --pred '" + root() + "/broken.json'" + out);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("predictions[0]."), std::string::npos) << r.err;
    r = run_ov9d("eval --dataset '" + root() + "/nowhere' --pred '" + write_truth_predictions() +
                 "'" + out);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("models_info.json"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(root() + "/bad/report.json"));
}

TEST_F(EvalCli, VisDrawsTheBoxesWhereTheyProjectAndTheNocsAsItIs) {
    const std::string out = root() + "/vis";
    const CliResult r = run_ov9d("vis --dataset '" + ds() + "' --out '" + out +
                                 "' --scenes can_001_000 --im-ids 0,2");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("vis: 2 images"), std::string::npos) << r.out;
    const std::string scene = ds() + "/train/can_001_000";
    const Image<std::uint8_t> png =
        read_image_file<std::uint8_t>(out + "/train/can_001_000/000002.png", "png", 3, "vis");
    ASSERT_EQ(png.width, 2 * 96);  // boxes, NOCS (truth); no prediction panel
    const int band = png.height - 72;
    // A corner of the ground-truth box, projected: the pixel holding it is drawn green.
    const SceneGtInstance gt = read_scene_gt(scene + "/scene_gt.json").at(2)[0];
    const SceneCamera cam = read_scene_camera(scene + "/scene_camera.json").at(2);
    const ModelsInfo models = read_models_info(ds() + "/models/models_info.json");
    const Pose9D box = box_pose(models.at(gt.obj_id), gt.cam_from_model);
    int green_corners = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 s(corner & 1 ? 0.5 : -0.5, corner & 2 ? 0.5 : -0.5, corner & 4 ? 0.5 : -0.5);
        const Vec3 p = cam.K * (box.R * s.cwiseProduct(box.size) + box.t);
        const int u = int(std::floor(p.x() / p.z())), v = int(std::floor(p.y() / p.z()));
        if (u < 0 || v < 0 || u >= 96 || v >= 72) continue;
        bool green = false;
        for (int dv = -1; dv <= 1; ++dv)
            for (int du = -1; du <= 1; ++du) {
                const int x = std::clamp(u + du, 0, 95), y = std::clamp(v + dv, 0, 71);
                green |= png.at(x, band + y, 1) > 200 && png.at(x, band + y, 0) < 60;
            }
        green_corners += green;
    }
    EXPECT_GE(green_corners, 6);
    // The truth NOCS panel is the dataset's NOCS map, in 8 bits.
    DatasetLayout layout;
    layout.root = ds();
    const Image<std::uint8_t> nocs8 =
        nocs_to_rgb8(read_dataset_nocs(layout, "train", "can_001_000", 2));
    for (int y = 0; y < 72; ++y)
        for (int x = 0; x < 96; ++x)
            for (int c = 0; c < 3; ++c)
                ASSERT_EQ(png.at(96 + x, band + y, c), nocs8.at(x, y, c)) << x << "," << y;
    EXPECT_TRUE(fs::exists(out + "/train/can_001_000/contact_sheet.png"));
    const CliResult bad =
        run_ov9d("vis --dataset '" + ds() + "' --out '" + out + "' --scenes nothing_000");
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.err.find("no scene 'nothing_000'"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace ov9d::test
