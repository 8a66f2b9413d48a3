// predictions.json and BOP's results CSV: what is written is read back the same, failures carry
// no pose, and a broken file is refused with the entry and the field named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../cli/run_cli.h"
#include "ov9d/core/error.h"
#include "ov9d/io/predictions.h"

namespace ov9d {
namespace {

namespace fs = std::filesystem;

PredictionsFile sample() {
    PredictionsFile f;
    f.method = "nocs";
    f.options = {{"seed", 3}};
    Prediction ok;
    ok.split = "test";
    ok.scene = "000007";
    ok.im_id = 4;
    ok.gt_index = 1;
    ok.obj_id = 12;
    ok.category = "mug";
    ok.fit = InstanceFit::success();
    ok.fit.pose.R = axis_angle(Vec3(0, 1, 0), 0.25);
    ok.fit.pose.t = Vec3(10.5, -3.25, 812);
    ok.fit.pose.size = Vec3(80, 95.5, 80);
    ok.fit.score = 0.75;
    ok.fit.points = 400;
    ok.fit.inliers = 300;
    ok.time_s = 0.002;
    Prediction failed = ok;
    failed.gt_index = 2;
    failed.fit =
        InstanceFit::failure(FitStatus::EmptyMask, "empty mask_visib (the object is not visible)");
    f.predictions = {ok, failed};
    return f;
}

TEST(PredictionsJson, RoundTripsAndWritesNoPoseForFailures) {
    const std::string dir = test::make_temp_dir("predictions");
    const PredictionsFile f = sample();
    write_predictions_json(dir + "/p.json", f);
    const PredictionsFile back = read_predictions_json(dir + "/p.json");
    ASSERT_EQ(back.predictions.size(), 2u);
    EXPECT_EQ(back.method, "nocs");
    EXPECT_EQ(back.options, f.options);
    const Prediction& p = back.predictions[0];
    EXPECT_EQ(p.split, "test");
    EXPECT_EQ(p.scene, "000007");
    EXPECT_EQ(p.im_id, 4);
    EXPECT_EQ(p.gt_index, 1);
    EXPECT_EQ(p.obj_id, 12);
    EXPECT_EQ(p.category, "mug");
    EXPECT_TRUE(p.fit.ok());
    EXPECT_EQ(p.fit.detail, "");
    EXPECT_EQ(p.fit.pose.R, f.predictions[0].fit.pose.R);  // shortest repr round-trips exactly
    EXPECT_EQ(p.fit.pose.t, f.predictions[0].fit.pose.t);
    EXPECT_EQ(p.fit.pose.size, f.predictions[0].fit.pose.size);
    EXPECT_EQ(p.fit.score, 0.75);
    EXPECT_EQ(p.fit.inliers, 300);
    EXPECT_FALSE(back.predictions[1].fit.ok());
    EXPECT_EQ(back.predictions[1].fit.status, FitStatus::EmptyMask);
    EXPECT_EQ(back.predictions[1].fit.detail, "empty mask_visib (the object is not visible)");
    // R is row-major: R[2] is row 0, column 2 (sin 0.25 for a rotation about y).
    const Json raw = read_json(dir + "/p.json");
    EXPECT_NEAR(raw["predictions"][0]["R"][2].get<double>(), std::sin(0.25), 1e-15);
    EXPECT_TRUE(raw["predictions"][1]["R"].is_null());
    EXPECT_TRUE(raw["predictions"][1]["size"].is_null());
    EXPECT_EQ(raw["predictions"][0]["status"], "ok");
    EXPECT_EQ(raw["predictions"][1]["status"], "empty_mask");
    EXPECT_EQ(raw["predictions"][1]["detail"], "empty mask_visib (the object is not visible)");
    // One prediction per line.
    const std::string text = predictions_json_text(f);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2 + 6);  // + {, method, options, [, ], }
    fs::remove_all(dir);
}

TEST(PredictionsJson, BrokenEntriesAreNamed) {
    struct Bad {
        const char* json;
        const char* message;
    };
    const Bad bad[] = {
        {R"([])", "expected an object with \"predictions\""},
        {R"({"predictions": {}})", "expected \"predictions\": an array"},
        {R"({"predictions": [{"im_id": 0, "gt_index": 0, "obj_id": 1}]})",
         "missing predictions[0].scene"},
        {R"({"predictions": [{"scene": "a", "im_id": 0, "gt_index": 0, "obj_id": 1,
            "R": [1, 0, 0, 0, 1, 0, 0, 0, 2], "t": [0, 0, 1], "size": [1, 1, 1]}]})",
         "predictions[0].R is not a rotation"},
        {R"({"predictions": [{"scene": "a", "im_id": 0, "gt_index": 0, "obj_id": 1,
            "status": "ok", "R": null, "t": [0, 0, 1], "size": [1, 1, 1]}]})",
         "missing predictions[0].R"},
        {R"({"predictions": [{"scene": "a", "im_id": 0, "gt_index": 0, "obj_id": 1,
            "R": [1, 0, 0, 0, 1, 0, 0, 0, 1], "t": [0, 0], "size": [1, 1, 1]}]})",
         "predictions[0].t has 2 numbers"},
        {R"({"predictions": [{"scene": 7, "im_id": 0, "gt_index": 0, "obj_id": 1}]})",
         "predictions[0].scene is a number, expected a string"},
    };
    for (const Bad& b : bad) {
        try {
            parse_predictions_json(parse_json(b.json, "p.json"), "p.json");
            ADD_FAILURE() << b.json;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos)
                << e.what() << " / " << b.message;
            EXPECT_EQ(e.file(), "p.json");
        }
    }
}

TEST(FitStatusNames, AreTheDocumentedOnesAndReadBack) {
    // Files hold these names: a rename breaks every reader of old files.
    const std::vector<std::string> expected = {"ok",
                                               "unreadable_image",
                                               "image_size_mismatch",
                                               "no_prediction_file",
                                               "bad_prediction",
                                               "empty_mask",
                                               "no_depth",
                                               "nonfinite_nocs",
                                               "no_nocs",
                                               "too_few_points",
                                               "degenerate_points",
                                               "no_consensus",
                                               "other"};
    ASSERT_EQ(kFitStatusCount, int(expected.size()));
    for (int s = 0; s < kFitStatusCount; ++s) {
        EXPECT_EQ(fit_status_name(FitStatus(s)), expected[s]);
        EXPECT_EQ(fit_status_from_name(expected[s]), FitStatus(s)) << expected[s];
    }
    EXPECT_EQ(fit_status_from_name(""), FitStatus::Other);
    EXPECT_EQ(fit_status_from_name("OK"), FitStatus::Other);
    EXPECT_EQ(fit_status_from_name("no depth"), FitStatus::Other);
}

TEST(PredictionsJson, EveryStatusRoundTripsWithItsDetail) {
    PredictionsFile f = sample();
    f.predictions.resize(1);  // the posed one
    for (int s = 0; s < kFitStatusCount; ++s) {
        if (FitStatus(s) == FitStatus::Ok) continue;
        Prediction p = f.predictions[0];
        p.gt_index = 10 + s;
        p.fit = InstanceFit::failure(FitStatus(s), "why " + std::to_string(s) + " (3 pixels)", s);
        f.predictions.push_back(p);
    }
    const PredictionsFile back =
        parse_predictions_json(parse_json(predictions_json_text(f), "p.json"), "p.json");
    ASSERT_EQ(back.predictions.size(), f.predictions.size());
    for (std::size_t i = 0; i < f.predictions.size(); ++i) {
        const InstanceFit& want = f.predictions[i].fit;
        const InstanceFit& got = back.predictions[i].fit;
        SCOPED_TRACE(fit_status_name(want.status));
        EXPECT_EQ(got.status, want.status);
        EXPECT_EQ(got.detail, want.detail);
        EXPECT_EQ(got.points, want.points);
        EXPECT_EQ(got.ok(), i == 0);
    }
    EXPECT_EQ(predictions_json_text(back), predictions_json_text(f));
}

TEST(PredictionsJson, AnotherToolsReasonIsKeptAsOtherWithItsText) {
    const char* json = R"json({"predictions": [
        {"scene": "a", "im_id": 0, "gt_index": 0, "obj_id": 1, "status": "low confidence"},
        {"scene": "a", "im_id": 0, "gt_index": 1, "obj_id": 1, "status": "Empty Mask",
         "detail": "0 px"},
        {"scene": "a", "im_id": 0, "gt_index": 2, "obj_id": 1, "status": "no_depth",
         "detail": "no depth under mask_visib (3 pixels)", "R": null},
        {"scene": "a", "im_id": 0, "gt_index": 3, "obj_id": 1, "status": "other",
         "detail": "as written"},
        {"scene": "a", "im_id": 0, "gt_index": 4, "obj_id": 1,
         "R": [1, 0, 0, 0, 1, 0, 0, 0, 1], "t": [0, 0, 500], "size": [10, 20, 30]}]})json";
    const PredictionsFile f = parse_predictions_json(parse_json(json, "p.json"), "p.json");
    ASSERT_EQ(f.predictions.size(), 5u);
    const std::pair<FitStatus, std::string> expected[] = {
        {FitStatus::Other, "low confidence"},
        {FitStatus::Other, "Empty Mask: 0 px"},
        {FitStatus::NoDepth, "no depth under mask_visib (3 pixels)"},
        {FitStatus::Other, "as written"},
        {FitStatus::Ok, ""},  // no status: a pose
    };
    for (std::size_t i = 0; i < f.predictions.size(); ++i) {
        EXPECT_EQ(f.predictions[i].fit.status, expected[i].first) << i;
        EXPECT_EQ(f.predictions[i].fit.detail, expected[i].second) << i;
    }
    EXPECT_EQ(f.predictions[4].fit.pose.t, Vec3(0, 0, 500));
    // Written back under the name "other", the text kept, and read the same again.
    const Json written = parse_json(predictions_json_text(f), "back.json");
    EXPECT_EQ(written["predictions"][0]["status"], "other");
    EXPECT_EQ(written["predictions"][0]["detail"], "low confidence");
    EXPECT_EQ(predictions_json_text(parse_predictions_json(written, "back.json")),
              predictions_json_text(f));
}

TEST(BopResultsCsv, OnlyPosedInstancesWithTheImageTime) {
    const std::string dir = test::make_temp_dir("predictions_csv");
    PredictionsFile f = sample();
    Prediction other = f.predictions[0];
    other.gt_index = 3;
    other.time_s = 0.001;
    f.predictions.push_back(other);
    write_bop_results_csv(dir + "/r.csv", f.predictions);
    std::ifstream in(dir + "/r.csv");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string csv = ss.str();
    const std::string c = python_float_repr(std::cos(0.25)), s = python_float_repr(std::sin(0.25));
    const std::string row = "7,4,12,0.75," + c + " 0.0 " + s + " 0.0 1.0 0.0 -" + s + " 0.0 " + c +
                            ",10.5 -3.25 812.0,0.005\n";  // the failed one took time too
    EXPECT_EQ(csv, "scene_id,im_id,obj_id,score,R,t,time\n" + row + row);
    f.predictions[0].scene = "bottle_001_000";
    EXPECT_FALSE(scenes_are_numeric(f.predictions));
    EXPECT_THROW(write_bop_results_csv(dir + "/s.csv", f.predictions), Error);
    EXPECT_FALSE(fs::exists(dir + "/s.csv"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace ov9d
