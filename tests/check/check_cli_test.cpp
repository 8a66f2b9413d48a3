// `ov9d check` end to end on a frame the renderer made: clean it passes; each copy corrupted one
// way fails with the finding that names the file and the image.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../cli/run_cli.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/nocs_image.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;

const std::string kScene = "/train/fuze_000/";

class CheckCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        base_ = new std::string(make_temp_dir("check_cli"));
        const std::string frame = *base_ + "/frame";
        render_ = new CliResult(run_ov9d("render frame --object '" + std::string(OV9D_TEST_DATA) +
                                         "/meshes/fuze.obj' --unit m --out '" + frame +
                                         "' --width 64 --height 48 --spp 1 --force"));
    }
    static void TearDownTestSuite() {
        fs::remove_all(*base_);
        delete base_;
        delete render_;
    }
    void SetUp() override {
        ASSERT_EQ(render_->exit_code, 0) << render_->err;
        // A private copy to corrupt.
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = *base_ + "/" + info->name();
        fs::copy(*base_ + "/frame", root_, fs::copy_options::recursive);
    }

    std::string file(const std::string& rel) const { return root_ + kScene + rel; }

    CliResult check(const std::string& flags = "") const {
        return run_ov9d("check " + flags + " '" + root_ + "'");
    }

    // Runs `check --json`, expects exit code 1 and returns the findings.
    Json failing_findings() const {
        const CliResult r = check("--json");
        EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
        return parse_json(r.out, "check --json")["findings"];
    }

    // A pixel of the object, from the mask_visib of gt 0.
    std::pair<int, int> object_pixel() const {
        const MaskImage m = read_mask_png(file("mask_visib/000000_000000.png"));
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x)
                if (m.at(x, y)) return {x, y};
        return {-1, -1};
    }

    static std::string* base_;
    static CliResult* render_;
    std::string root_;
};
std::string* CheckCli::base_ = nullptr;
CliResult* CheckCli::render_ = nullptr;

// The one finding of `check` in `findings`: it names `path`, image 0 and gt `gt` (null: none).
void expect_finding(const Json& findings, const std::string& check, const std::string& path,
                    const Json& gt, const std::string& message_part = "") {
    int matches = 0;
    for (const Json& f : findings) {
        if (f["check"] != check) continue;
        ++matches;
        EXPECT_EQ(f["severity"], "error") << f.dump();
        EXPECT_EQ(f["file"], path) << f.dump();
        EXPECT_EQ(f["im_id"], 0) << f.dump();
        EXPECT_EQ(f["gt_index"], gt) << f.dump();
        EXPECT_NE(f["message"].get<std::string>().find(message_part), std::string::npos)
            << f.dump();
    }
    EXPECT_EQ(matches, 1) << check << " in " << findings.dump(1);
}

TEST_F(CheckCli, RenderedFramePasses) {
    const CliResult r = check();
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(r.out.find("error:"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("warning:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("checked 1 scene, 1 image, 1 instance, 1 model, "), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(": 0 errors, 0 warnings\n"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("check: 1/1 images"), std::string::npos) << r.err;  // progress
}

TEST_F(CheckCli, JsonReportParsesAndCounts) {
    const CliResult r = check("--json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Json report = parse_json(r.out, "check --json");
    EXPECT_EQ(report["ok"], true);
    EXPECT_EQ(report["dataset"], root_);
    EXPECT_EQ(report["scenes"], 1);
    EXPECT_EQ(report["images"], 1);
    EXPECT_EQ(report["instances"], 1);
    EXPECT_EQ(report["models"], 1);
    EXPECT_EQ(report["errors"], 0);
    EXPECT_EQ(report["findings"], Json::array());
    // Every visible pixel was compared: the frame's px_count_visib.
    const Json info = read_json(file("scene_gt_info.json"));
    EXPECT_EQ(report["nocs_pixels"], info["0"][0]["px_count_visib"]);
    EXPECT_GT(report["nocs_pixels"].get<int>(), 50);
}

TEST_F(CheckCli, MaskVisibPixelOutsideMask) {
    MaskImage visib = read_mask_png(file("mask_visib/000000_000000.png"));
    const MaskImage mask = read_mask_png(file("mask/000000_000000.png"));
    ASSERT_EQ(mask.at(0, 0), 0);  // the object is in the middle of the frame
    visib.at(0, 0) = 255;
    write_mask_png(file("mask_visib/000000_000000.png"), visib);
    const CliResult r = check();
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.out.find("error: " + file("mask_visib/000000_000000.png") +
                         ": im 0 gt 0: 1 pixel set outside the mask (first at (0, 0))\n"),
              std::string::npos)
        << r.out;
}

TEST_F(CheckCli, ZeroDepthUnderMaskVisib) {
    const auto [x, y] = object_pixel();
    DepthImage depth = read_depth_png(file("depth/000000.png"));
    depth.at(x, y) = 0;
    write_depth_png(file("depth/000000.png"), depth);
    const Json findings = failing_findings();
    expect_finding(findings, "depth", file("depth/000000.png"), 0,
                   "no depth (0) at 1 pixel of mask_visib (first at (" + std::to_string(x) + ", " +
                       std::to_string(y) + "))");
    expect_finding(findings, "px_count_valid", file("scene_gt_info.json"), 0);
}

TEST_F(CheckCli, PxCountVisibChanged) {
    Json info = read_json(file("scene_gt_info.json"));
    const int visib = info["0"][0]["px_count_visib"];
    info["0"][0]["px_count_visib"] = visib + 1;
    write_bop_json(file("scene_gt_info.json"), info);
    const Json findings = failing_findings();
    expect_finding(findings, "px_count_visib", file("scene_gt_info.json"), 0,
                   "px_count_visib is " + std::to_string(visib + 1) + ", mask_visib has " +
                       std::to_string(visib) + " pixels");
}

TEST_F(CheckCli, VisibFractChanged) {
    Json info = read_json(file("scene_gt_info.json"));
    info["0"][0]["visib_fract"] = info["0"][0]["visib_fract"].get<double>() * 0.9;
    write_bop_json(file("scene_gt_info.json"), info);
    const Json findings = failing_findings();
    ASSERT_EQ(findings.size(), 1u) << findings.dump(1);
    expect_finding(findings, "visib_fract", file("scene_gt_info.json"), 0);
}

TEST_F(CheckCli, NonOrthonormalRotation) {
    Json gt = read_json(file("scene_gt.json"));
    for (int k = 0; k < 3; ++k)
        gt["0"][0]["cam_R_m2c"][k] = gt["0"][0]["cam_R_m2c"][k].get<double>() * 1.1;
    write_bop_json(file("scene_gt.json"), gt);
    const Json findings = failing_findings();
    // The typed reader rejects it; its message is the finding.
    expect_finding(findings, "scene_gt", file("scene_gt.json"), 0,
                   "cam_R_m2c is not a rotation matrix");
}

TEST_F(CheckCli, ObjectBehindTheCamera) {
    Json gt = read_json(file("scene_gt.json"));
    gt["0"][0]["cam_t_m2c"][2] = -gt["0"][0]["cam_t_m2c"][2].get<double>();
    write_bop_json(file("scene_gt.json"), gt);
    const Json findings = failing_findings();
    expect_finding(findings, "pose", file("scene_gt.json"), 0, "the object is behind the camera");
}

TEST_F(CheckCli, NocsPixelPerturbed) {
    const auto [x, y] = object_pixel();
    NocsPngImage nocs = read_nocs_png(file("nocs/000000.png"));
    nocs.at(x, y, 0) = std::uint16_t(nocs.at(x, y, 0) + (nocs.at(x, y, 0) > 32768 ? -655 : 655));
    write_nocs_png(file("nocs/000000.png"), nocs_from_png_values(nocs));
    const Json findings = failing_findings();
    ASSERT_EQ(findings.size(), 1u) << findings.dump(1);
    expect_finding(
        findings, "nocs", file("nocs/000000.png"), 0,
        "at 1 of " +
            std::to_string(
                read_json(file("scene_gt_info.json"))["0"][0]["px_count_visib"].get<int>()) +
            " pixels: worst 0.01");
    EXPECT_NE(findings[0]["message"].get<std::string>().find("at (" + std::to_string(x) + ", " +
                                                             std::to_string(y) + ")"),
              std::string::npos);
}

TEST_F(CheckCli, TruncatedRgbPng) {
    const std::string rgb = file("rgb/000000.png");
    fs::resize_file(rgb, fs::file_size(rgb) / 2);
    const Json findings = failing_findings();
    ASSERT_EQ(findings.size(), 1u) << findings.dump(1);
    expect_finding(findings, "decode", rgb, nullptr, "truncated PNG");
}

TEST_F(CheckCli, DeletedMask) {
    fs::remove(file("mask/000000_000000.png"));
    const CliResult r = check();
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.out.find("error: " + file("mask/000000_000000.png") + ": im 0 gt 0: missing\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(": 1 error, 0 warnings\n"), std::string::npos) << r.out;
}

TEST_F(CheckCli, DiameterChanged) {
    const std::string path = root_ + "/models/models_info.json";
    Json models = read_json(path);
    models["1"]["diameter"] = models["1"]["diameter"].get<double>() + 1.0;
    write_bop_json(path, models);
    const CliResult r = check("--json");
    EXPECT_EQ(r.exit_code, 1);
    const Json findings = parse_json(r.out, "check --json")["findings"];
    ASSERT_EQ(findings.size(), 1u) << findings.dump(1);
    EXPECT_EQ(findings[0]["check"], "models_info");
    EXPECT_EQ(findings[0]["file"], path);
    EXPECT_NE(findings[0]["message"].get<std::string>().find("obj 1: diameter is "),
              std::string::npos);
}

TEST_F(CheckCli, DepthOfAnotherSize) {
    write_depth_png(file("depth/000000.png"),
                    DepthImage{32, 24, 1, std::vector<std::uint16_t>(32 * 24, 0)});
    const Json findings = failing_findings();
    expect_finding(findings, "image_size", file("depth/000000.png"), nullptr,
                   "is 32×24, camera.json says 64×48");
}

TEST_F(CheckCli, MaxFindingsSaysHowManyMore) {
    // Three missing files, all of check "files": one is shown, two are counted.
    for (const char* rel :
         {"mask/000000_000000.png", "mask_visib/000000_000000.png", "nocs/000000.png"})
        fs::remove(file(rel));
    const CliResult r = check("--max-findings 1");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.out.find("… and 2 more error findings of check files\n"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(": 3 errors, 0 warnings\n"), std::string::npos) << r.out;
}

TEST_F(CheckCli, NotADatasetIsOneErrorLine) {
    const CliResult r = run_ov9d("check '" + root_ + "/models'");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("error: " + root_ + "/models: not a BOP dataset", 0), 0u) << r.err;
}

}  // namespace
}  // namespace ov9d::test
