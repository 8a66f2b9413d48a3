// `ov9d render single` with the backgrounds that need files or scenery: photographs behind the
// object, lat-long environment maps lighting it, and a ground plane under it. Each must render
// the same bytes whatever --jobs, pass `ov9d check`, and show what the recipe asked for.
#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ov9d/io/bop_images.h"
#include "ov9d/io/image_file.h"
#include "ov9d/io/rgb_image.h"
#include "run_cli.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;

const std::string kObjects = std::string(OV9D_SOURCE_DIR) + "/examples/objects";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Every regular file below `root` (relative path → bytes).
std::map<std::string, std::string> tree(const fs::path& root) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root))
        if (entry.is_regular_file())
            files[fs::relative(entry.path(), root).string()] = slurp(entry.path());
    return files;
}

std::string render(const fs::path& recipe, const fs::path& out, const std::string& extra) {
    const CliResult r =
        run_ov9d("render single --objects " + kObjects + " --recipe " + recipe.string() +
                 " --out " + out.string() + " --only can_001,duck_001 " + extra + " 2>&1");
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return r.out;
}

void expect_check_passes(const fs::path& dataset) {
    const CliResult r = run_ov9d("check " + dataset.string() + " 2>/dev/null");
    EXPECT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find(" 0 errors, 0 warnings"), std::string::npos) << r.out;
}

class RenderSingleBackgrounds : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = make_temp_dir("render_single_backgrounds");
        // A photograph: left half pure red, right half pure blue (sRGB), 32×16.
        Rgb8Image photo;
        photo.width = 32;
        photo.height = 16;
        photo.channels = 3;
        photo.pixels.assign(size_t(32) * 16 * 3, 0);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 32; ++x) photo.at(x, y, x < 16 ? 0 : 2) = 255;
        fs::create_directories(dir_ / "photos");
        write_rgb_image((dir_ / "photos" / "red_blue.png").string(), photo);
        // A lat-long sky: bright upper hemisphere, dark lower one.
        Image<float> sky;
        sky.width = 16;
        sky.height = 8;
        sky.channels = 3;
        sky.pixels.resize(size_t(16) * 8 * 3);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 16; ++x)
                for (int c = 0; c < 3; ++c) sky.at(x, y, c) = y < 4 ? 1.0f : 0.05f;
        fs::create_directories(dir_ / "skies");
        write_image_file((dir_ / "skies" / "sky.exr").string(), sky, "openexr", "zip", "sky");
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path write_recipe(const std::string& name, const std::string& json) {
        const fs::path path = dir_ / name;
        write_text(path.string(), json);
        return path;
    }

    fs::path dir_;
};

TEST_F(RenderSingleBackgrounds, PhotosBehindAndSkyMapsLightingAreDeterministicAndCheckClean) {
    const fs::path recipe =
        write_recipe("photos.json",
                     R"({"views": 3, "camera": {"width": 64, "height": 48}, "spp": 4, "rgb": "png",
            "background": {"type": "images", "folder": "photos"},
            "environment": {"maps": "skies", "map_strength": [0.5, 1.5]}})");
    render(recipe, dir_ / "one", "--jobs 1");
    render(recipe, dir_ / "two", "--jobs 2");
    EXPECT_EQ(tree(dir_ / "one"), tree(dir_ / "two"));
    expect_check_passes(dir_ / "one");

    // Where the object is not, the frame shows the photograph: pure red or pure blue, except
    // along the seam and next to the object's silhouette.
    for (const char* scene : {"can_001_000", "duck_001_000"})
        for (int im = 0; im < 3; ++im) {
            const std::string name = "00000" + std::to_string(im);
            const fs::path base = dir_ / "one" / "train" / scene;
            const Rgb8Image rgb = read_rgb_image((base / "rgb" / (name + ".png")).string());
            const MaskImage mask = read_mask_png((base / "mask" / (name + "_000000.png")).string());
            int background = 0, photo = 0;
            for (int y = 0; y < rgb.height; ++y)
                for (int x = 0; x < rgb.width; ++x) {
                    if (mask.at(x, y)) continue;
                    ++background;
                    const int r = rgb.at(x, y, 0), g = rgb.at(x, y, 1), b = rgb.at(x, y, 2);
                    photo += g == 0 && ((r == 255 && b == 0) || (r == 0 && b == 255));
                }
            SCOPED_TRACE(std::string(scene) + " im " + name);
            EXPECT_GT(background, 0);
            EXPECT_GT(photo, 0.8 * background);
        }
}

TEST_F(RenderSingleBackgrounds, AGroundPlaneIsSeenBelowTheObjectButIsNotAnnotated) {
    const fs::path recipe =
        write_recipe("ground.json",
                     R"({"views": 3, "camera": {"width": 64, "height": 48}, "spp": 4, "rgb": "png",
            "up": [0, 0, 1], "elevation_deg": [10, 60],
            "background": {"type": "ground", "color_min": [0.5, 0.5, 0.5],
                           "color_max": [0.5, 0.5, 0.5]}})");
    render(recipe, dir_ / "one", "--jobs 1");
    render(recipe, dir_ / "two", "--jobs 2");
    EXPECT_EQ(tree(dir_ / "one"), tree(dir_ / "two"));
    expect_check_passes(dir_ / "one");
    for (const char* scene : {"can_001_000", "duck_001_000"})
        for (int im = 0; im < 3; ++im) {
            const std::string name = "00000" + std::to_string(im);
            const fs::path base = dir_ / "one" / "train" / scene;
            const DepthImage depth = read_depth_png((base / "depth" / (name + ".png")).string());
            const MaskImage mask = read_mask_png((base / "mask" / (name + "_000000.png")).string());
            SCOPED_TRACE(std::string(scene) + " im " + name);
            // Cameras above the plane look down at the object: the bottom row sees ground.
            int ground = 0;
            for (int x = 0; x < depth.width; ++x)
                ground += depth.at(x, depth.height - 1) > 0 && !mask.at(x, depth.height - 1);
            EXPECT_EQ(ground, depth.width);
            // The plane's far edge is depth too: it never clamps (the frame's depth_scale grows).
            EXPECT_EQ(std::count(depth.pixels.begin(), depth.pixels.end(), 65535), 0);
        }
    // A camera allowed below the plane would see its underside: refused, naming the key.
    const fs::path below = write_recipe(
        "below.json",
        R"({"views": 1, "elevation_deg": [-30, 60], "background": {"type": "ground"}})");
    const CliResult r = run_ov9d("render single --objects " + kObjects + " --recipe " +
                                 below.string() + " --out " + (dir_ / "below").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("elevation_deg"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "below"));
}

}  // namespace
}  // namespace ov9d::test
