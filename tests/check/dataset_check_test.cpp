// check_dataset on a hand-built dataset whose every number is known (tiny_dataset.h): clean it
// has no finding; each corruption gives the finding that names it, and nothing throws.
#include "ov9d/check/dataset_check.h"
#include "../check/findings_of.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <tbb/global_control.h>

#include "../cli/run_cli.h"
#include "ov9d/check/nocs_check.h"
#include "ov9d/core/error.h"
#include "tiny_dataset.h"

namespace ov9d::check_test {
namespace {

namespace fs = std::filesystem;

class TinyCheck : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = test::make_temp_dir("check_tiny");
        write_tiny_scene(root_, "000000");
    }
    void TearDown() override { fs::remove_all(root_); }

    std::string scene_file(const std::string& rel, const std::string& scene = "000000") const {
        return root_ + "/train/" + scene + "/" + rel;
    }
    CheckReport check(CheckOptions options = {}) const { return check_dataset(root_, options); }

    std::string root_;
};

using test::all_lines;
using test::of_check;

TEST_F(TinyCheck, CleanDatasetHasNoErrorsAndCountsWhatItChecked) {
    const CheckReport r = check();
    EXPECT_EQ(r.errors, 0) << all_lines(r);
    EXPECT_EQ(r.warnings, 0) << all_lines(r);
    EXPECT_EQ(r.scenes, 1);
    EXPECT_EQ(r.images, 1);
    EXPECT_EQ(r.instances, 1);
    EXPECT_EQ(r.models, 1);
    EXPECT_EQ(r.nocs_pixels, 16);  // the 4×4 pixels of the front face
    EXPECT_TRUE(r.ok());
}

// NOCS taken at the pixels' corners instead of their centres is off by half a pixel
// (2.45 mm at z = 490, 0.07 of the diagonal): every pixel must fail.
TEST_F(TinyCheck, NocsAtPixelCornersFailsByHalfAPixel) {
    TinyOptions corner;
    corner.nocs_pixel_offset = 0.0;
    write_tiny_scene(root_, "000000", corner);
    const CheckReport r = check();
    const std::vector<Finding> nocs = of_check(r, "nocs");
    ASSERT_EQ(nocs.size(), 1u) << all_lines(r);
    EXPECT_EQ(nocs[0].severity, Severity::Error);
    EXPECT_EQ(nocs[0].file, scene_file("nocs/000000.png"));
    EXPECT_EQ(nocs[0].im_id, 0);
    EXPECT_EQ(nocs[0].gt_index, 0);
    EXPECT_NE(nocs[0].message.find("at 16 of 16 pixels"), std::string::npos) << nocs[0].message;
    EXPECT_EQ(r.errors, 1) << all_lines(r);
}

TEST(NocsCheck, PixelCentreBackProjectionAndUncentredModels) {
    Mat3 K;
    K << 100, 0, 4, 0, 200, 3, 0, 0, 1;
    // Pixel 3's centre is 3.5: half a pixel left of cx = 4.
    const Vec3 p = back_project_pixel_centre(K, 3, 3, 500);
    EXPECT_DOUBLE_EQ(p.x(), -0.5 / 100 * 500);
    EXPECT_DOUBLE_EQ(p.y(), 0.5 / 200 * 500);
    EXPECT_DOUBLE_EQ(p.z(), 500);

    ObjectInfo model;  // a 3×4×12 box with its min corner at the origin: diagonal 13
    model.bbox_min_mm = Vec3::Zero();
    model.bbox_size_mm = Vec3(3, 4, 12);
    const Vec3 centre = nocs_of_model_point(Vec3(1.5, 2, 6), model);
    EXPECT_NEAR((centre - Vec3::Constant(0.5)).norm(), 0, 1e-15);
    const Vec3 corner = nocs_of_model_point(Vec3(3, 4, 12), model);
    EXPECT_NEAR((corner - (Vec3(1.5, 2, 6) / 13 + Vec3::Constant(0.5))).norm(), 0, 1e-15);

    // Half a depth step (0.05 mm along z) on the optical axis of a 13 mm object.
    EXPECT_NEAR(nocs_tolerance(Vec3(0, 0, 500), 0.1, model), 1e-3 + 0.05 / 13 + 1 / 65535.0, 1e-15);
    // Off-axis the step is longer along the ray: |p| / z = √2 here.
    EXPECT_NEAR(nocs_tolerance(Vec3(500, 0, 500), 0.1, model),
                1e-3 + 0.05 * std::sqrt(2.0) / 13 + 1 / 65535.0, 1e-15);
}

TEST_F(TinyCheck, ForeignDatasetWithoutOptionalPartsIsNotAnError) {
    for (const char* folder : {"mask", "nocs", "depth"}) fs::remove_all(scene_file(folder));
    fs::remove(root_ + "/camera.json");
    const CheckReport r = check();
    EXPECT_EQ(r.errors, 0) << all_lines(r);
    EXPECT_EQ(r.warnings, 0) << all_lines(r);
    EXPECT_EQ(r.infos, 3) << all_lines(r);  // camera.json, mask/ and depth/ are absent
    EXPECT_EQ(r.nocs_pixels, 0);
    // What is left is still checked: px_count_visib against mask_visib.
    Json info = read_json(scene_file("scene_gt_info.json"));
    info["0"][0]["px_count_visib"] = 15;
    write_bop_json(scene_file("scene_gt_info.json"), info);
    EXPECT_EQ(of_check(check(), "px_count_visib").size(), 1u);
}

// ITODD-style: 8-bit gray images in gray/ instead of rgb/; no camera.json, so the images are
// held to the first one's size (the depth's).
TEST_F(TinyCheck, GrayImagesAndSizesAgainstEachOther) {
    fs::remove_all(scene_file("rgb"));
    fs::remove(root_ + "/camera.json");
    fs::create_directories(scene_file("gray"));
    write_mask_png(scene_file("gray/000000.png"),
                   MaskImage{kW, kH, 1, std::vector<std::uint8_t>(kW * kH, 7)});
    const CheckReport clean = check();
    EXPECT_EQ(clean.errors, 0) << all_lines(clean);
    EXPECT_EQ(clean.warnings, 0) << all_lines(clean);

    write_mask_png(scene_file("gray/000000.png"),
                   MaskImage{4, 3, 1, std::vector<std::uint8_t>(4 * 3, 7)});
    const std::vector<Finding> f = of_check(check(), "image_size");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].file, scene_file("gray/000000.png"));
    EXPECT_EQ(f[0].message, "is 4×3, " + scene_file("depth/000000.png") + " is 8×6");
}

TEST_F(TinyCheck, BrokenJsonIsAFindingAndTheImagesAreStillChecked) {
    test::write_text(scene_file("scene_gt.json"), "{\"0\": [");
    test::write_text(scene_file("rgb/000000.png"), "not a png");
    CheckReport r;
    ASSERT_NO_THROW(r = check());
    const std::vector<Finding> gt = of_check(r, "scene_gt");
    ASSERT_EQ(gt.size(), 1u) << all_lines(r);
    EXPECT_EQ(gt[0].file, scene_file("scene_gt.json"));
    EXPECT_EQ(gt[0].im_id, -1);
    // scene_camera.json still lists im 0, so its files are checked.
    const std::vector<Finding> decode = of_check(r, "decode");
    ASSERT_EQ(decode.size(), 1u) << all_lines(r);
    EXPECT_EQ(decode[0].file, scene_file("rgb/000000.png"));
    EXPECT_EQ(decode[0].im_id, 0);
    EXPECT_EQ(r.images, 1);
}

TEST_F(TinyCheck, OneBrokenPoseCostsOneInstanceNamedByImageAndGt) {
    Json gt = read_json(scene_file("scene_gt.json"));
    gt["0"][0]["cam_R_m2c"][0] = 2.0;  // not orthonormal
    write_bop_json(scene_file("scene_gt.json"), gt);
    const CheckReport r = check();
    const std::vector<Finding> f = of_check(r, "scene_gt");
    ASSERT_EQ(f.size(), 1u) << all_lines(r);
    EXPECT_EQ(f[0].file, scene_file("scene_gt.json"));
    EXPECT_EQ(f[0].im_id, 0);
    EXPECT_EQ(f[0].gt_index, 0);
    EXPECT_EQ(f[0].message, "cam_R_m2c is not a rotation matrix");
    EXPECT_EQ(r.errors, 1) << all_lines(r);  // masks and gt_info are still checked, and agree
}

TEST_F(TinyCheck, MissingOrNonDatasetRootThrows) {
    EXPECT_THROW(check_dataset(root_ + "/nope"), Error);
    EXPECT_THROW(check_dataset(root_ + "/models"), Error);  // a folder, but no scene below it
    EXPECT_THROW(check_dataset(root_ + "/camera.json"), Error);
}

TEST_F(TinyCheck, InstanceCountsMustAgreeAcrossFiles) {
    Json info = read_json(scene_file("scene_gt_info.json"));
    info["0"].push_back(info["0"][0]);
    write_bop_json(scene_file("scene_gt_info.json"), info);
    const std::vector<Finding> f = of_check(check(), "ids");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].file, scene_file("scene_gt_info.json"));
    EXPECT_EQ(f[0].message, "has 2 instances, scene_gt.json has 1");
}

TEST_F(TinyCheck, UnreferencedRgbFileIsAWarning) {
    fs::copy_file(scene_file("rgb/000000.png"), scene_file("rgb/000007.png"));
    const CheckReport r = check();
    EXPECT_TRUE(r.ok());
    const std::vector<Finding> f = of_check(r, "files");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].severity, Severity::Warning);
    EXPECT_EQ(f[0].file, scene_file("rgb/000007.png"));
    EXPECT_EQ(f[0].im_id, 7);
}

TEST_F(TinyCheck, ModelsMustExistAndMatchModelsInfo) {
    Json gt = read_json(scene_file("scene_gt.json"));
    gt["0"][0]["obj_id"] = 5;
    write_bop_json(scene_file("scene_gt.json"), gt);
    Json models = read_json(root_ + "/models/models_info.json");
    models["1"]["size_y"] = 20.5;
    write_bop_json(root_ + "/models/models_info.json", models);
    const CheckReport r = check();
    std::vector<std::string> messages;
    for (const Finding& f : of_check(r, "models_info")) messages.push_back(f.message);
    EXPECT_EQ(messages, (std::vector<std::string>{
                            "obj 1: size_y is 20.5000, the model's is 20.0000 mm",
                            "obj 5 has no entry; " + scene_file("scene_gt.json") + " im 0 uses it",
                        }));
    const std::vector<Finding> files = of_check(r, "files");
    ASSERT_EQ(files.size(), 1u) << all_lines(r);
    EXPECT_EQ(files[0].file, root_ + "/models/obj_000005.ply");
    EXPECT_EQ(files[0].severity, Severity::Error);
    // Without the models check the missing models_info entry is still an error.
    CheckOptions no_models;
    no_models.models = false;
    const CheckReport quick = check(no_models);
    ASSERT_EQ(quick.errors, 1) << all_lines(quick);
    EXPECT_EQ(quick.findings[0].message, messages[1]);
    EXPECT_EQ(quick.models, 0);
}

TEST_F(TinyCheck, NocsWhereNoObjectIsVisible) {
    NocsPngImage nocs = read_nocs_png(scene_file("nocs/000000.png"));
    nocs.at(0, 0, 1) = 100;
    write_nocs_png(scene_file("nocs/000000.png"), nocs_from_png_values(nocs));
    const std::vector<Finding> f = of_check(check(), "nocs_background");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].file, scene_file("nocs/000000.png"));
    EXPECT_EQ(f[0].im_id, 0);
    EXPECT_EQ(f[0].gt_index, -1);
    EXPECT_NE(f[0].message.find("1 pixels have a NOCS value"), std::string::npos);
}

TEST_F(TinyCheck, DepthHolesAreErrorsUnlessAllowed) {
    DepthImage depth = read_depth_png(scene_file("depth/000000.png"));
    depth.at(3, 2) = 0;
    write_depth_png(scene_file("depth/000000.png"), depth);
    // px_count_valid (mask ∩ depth > 0) is now 15 as well.
    Json info = read_json(scene_file("scene_gt_info.json"));
    info["0"][0]["px_count_valid"] = 15;
    write_bop_json(scene_file("scene_gt_info.json"), info);

    const CheckReport strict = check();
    ASSERT_EQ(strict.errors, 1) << all_lines(strict);
    EXPECT_EQ(strict.findings[0].check, "depth");
    EXPECT_EQ(strict.findings[0].message,
              "no depth (0) at 1 pixel of mask_visib (first at (3, 2))");
    CheckOptions holes;
    holes.allow_depth_holes = true;
    const CheckReport lenient = check(holes);
    EXPECT_EQ(lenient.errors, 0) << all_lines(lenient);
    EXPECT_EQ(lenient.warnings, 1);
}

TEST_F(TinyCheck, GtInfoAgainstTheMasks) {
    Json info = read_json(scene_file("scene_gt_info.json"));
    info["0"][0]["px_count_valid"] = 17;
    info["0"][0]["px_count_all"] = 15;  // fewer than the 16 mask pixels
    info["0"][0]["visib_fract"] = 1.0;  // px_count_visib / px_count_all says 16 / 15
    info["0"][0]["bbox_obj"] = Json::array({3, 1, 2, 3});  // misses column 2
    info["0"][0]["bbox_visib"] = Json::array({2, 1, 4, 3});
    write_bop_json(scene_file("scene_gt_info.json"), info);
    const CheckReport r = check();
    std::vector<std::string> lines;
    for (const Finding& f : r.findings) lines.push_back(f.check + ": " + f.message);
    EXPECT_EQ(lines, (std::vector<std::string>{
                         "bbox_obj: bbox_obj [3, 1, 2, 3] does not contain the mask's box "
                         "[2, 1, 3, 3]",
                         "bbox_visib: bbox_visib is [2, 1, 4, 3], mask_visib's box is [2, 1, 3, 3]",
                         "px_count_all: px_count_all is 15, less than px_count_visib 16",
                         "px_count_all: px_count_all is 15, less than the mask's 16 pixels",
                         "px_count_valid: px_count_valid is 17, the mask has 16 pixels with "
                         "depth > 0",
                         "visib_fract: visib_fract is 1.0, px_count_visib / px_count_all is "
                         "1.0666666666666667",
                     }));
}

TEST_F(TinyCheck, FindingsComeOutSortedWhateverTheThreads) {
    for (const char* scene : {"000001", "000002"}) write_tiny_scene(root_, scene);
    // One fault per scene, listed back to front.
    for (const char* scene : {"000002", "000001", "000000"})
        fs::remove(scene_file("mask/000000_000000.png", scene));
    const CheckReport a = check();
    CheckReport b;
    {
        const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
        b = check();
    }
    ASSERT_EQ(a.findings.size(), 3u) << all_lines(a);
    EXPECT_EQ(a.scenes, 3);
    EXPECT_EQ(a.images, 3);
    for (int s = 0; s < 3; ++s) {
        EXPECT_EQ(a.findings[s].scene, "train/00000" + std::to_string(s));
        EXPECT_EQ(a.findings[s].check, "files");
        EXPECT_EQ(a.findings[s].gt_index, 0);
    }
    EXPECT_EQ(all_lines(a), all_lines(b));
}

TEST_F(TinyCheck, SaturatedDepthIsAWarning) {
    DepthImage depth = read_depth_png(scene_file("depth/000000.png"));
    depth.at(0, 0) = 65535;  // background: no mask, so nothing else changes
    write_depth_png(scene_file("depth/000000.png"), depth);
    const CheckReport r = check();
    EXPECT_EQ(r.errors, 0) << all_lines(r);
    ASSERT_EQ(r.warnings, 1);
    EXPECT_EQ(r.findings[0].check, "depth");
}

TEST_F(TinyCheck, JsonAndLimitedListings) {
    for (const char* scene : {"000001", "000002"}) {
        write_tiny_scene(root_, scene);
        fs::remove(scene_file("mask/000000_000000.png", scene));
    }
    const CheckReport r = check();
    const Json all = to_json(r);
    EXPECT_EQ(all["errors"], 2);
    EXPECT_EQ(all["scenes"], 3);
    EXPECT_EQ(all["images"], 3);
    EXPECT_EQ(all["instances"], 3);
    EXPECT_EQ(all["ok"], false);
    ASSERT_EQ(all["findings"].size(), 2u);
    EXPECT_EQ(all["findings"][0]["file"], scene_file("mask/000000_000000.png", "000001"));
    EXPECT_EQ(all["findings"][0]["im_id"], 0);
    EXPECT_EQ(all["findings"][0]["gt_index"], 0);
    EXPECT_EQ(all["findings"][0]["check"], "files");
    EXPECT_EQ(all["findings"][0]["severity"], "error");

    const Json one = to_json(r, 1);
    ASSERT_EQ(one["findings"].size(), 1u);
    EXPECT_EQ(one["omitted"],
              Json::parse(R"([{"severity": "error", "check": "files", "count": 1}])"));
    EXPECT_EQ(format_finding(r.findings[0]),
              "error: " + scene_file("mask/000000_000000.png", "000001") + ": im 0 gt 0: missing");
    EXPECT_EQ(summary_line(r),
              "checked 3 scenes, 3 images, 3 instances, 1 model, 48 NOCS pixels: 2 errors, "
              "0 warnings");
}

}  // namespace
}  // namespace ov9d::check_test
