// The single-object recipe: defaults for missing keys, ranges, the camera preset, every error
// path with the key it names, and a to_json that parses back to itself.
#include "ov9d/scene/single_recipe.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../io/io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

const char* const kSource = "/recipes/r.json";

SingleRecipe parse(const std::string& text) {
    return parse_single_recipe(parse_json(text, kSource), kSource);
}

// Parsing `text` throws an ov9d::Error naming the recipe whose message contains `expected`.
void expect_error(const std::string& text, const std::string& expected) {
    SCOPED_TRACE(text);
    try {
        parse(text);
        ADD_FAILURE() << "no error; expected one containing: " << expected;
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), kSource);
        EXPECT_NE(e.reason().find(expected), std::string::npos)
            << "message: " << e.reason() << "\nexpected to contain: " << expected;
    }
}

void expect_range(const Range& r, double lo, double hi) {
    EXPECT_EQ(r.lo, lo);
    EXPECT_EQ(r.hi, hi);
}

TEST(SingleRecipe, MissingKeysTakeTheDefaults) {
    const SingleRecipe r = parse("{}");
    EXPECT_EQ(r.source, kSource);
    EXPECT_EQ(r.split, "train");
    EXPECT_EQ(r.views, 1000);
    EXPECT_EQ(r.views_per_scene, 1000);
    const Camera ycbv = ycbv_camera();
    EXPECT_EQ(r.camera.width, 640);
    EXPECT_EQ(r.camera.height, 480);
    EXPECT_EQ(r.camera.K, ycbv.K);
    EXPECT_EQ(r.up, Vec3::UnitY());
    expect_range(r.distance, 3, 5);
    expect_range(r.elevation_deg, -90, 90);
    expect_range(r.roll_deg, 0, 0);
    expect_range(r.lights.count, 1, 3);
    EXPECT_EQ(r.lights.type, LightType::Rect);
    expect_range(r.lights.distance, 3, 6);
    expect_range(r.lights.elevation_deg, 15, 80);
    expect_range(r.lights.power, 0.2, 0.8);
    EXPECT_EQ(r.environment.maps_folder, "");
    expect_range(r.environment.radiance, 0.1, 0.4);
    EXPECT_EQ(r.background.type, BackgroundType::Constant);
    EXPECT_EQ(r.background.images_folder, "");
    EXPECT_EQ(r.spp, 64);
    EXPECT_EQ(r.max_depth, 4);
    EXPECT_EQ(r.clamp_indirect, 10);
    EXPECT_EQ(r.depth_scale, 0.1);
    EXPECT_EQ(r.rgb, "jpg");
    EXPECT_EQ(r.seed, 0u);
    // null is "not given" too.
    EXPECT_EQ(parse(R"({"views": null})").views, 1000);
}

TEST(SingleRecipe, RangesAreANumberOrLoHi) {
    const SingleRecipe a = parse(R"({"distance": 4, "roll_deg": [-30, 30]})");
    expect_range(a.distance, 4, 4);
    expect_range(a.roll_deg, -30, 30);
    const SingleRecipe b = parse(R"({"distance": [2.5, 2.5], "lights": {"count": 0}})");
    expect_range(b.distance, 2.5, 2.5);
    expect_range(b.lights.count, 0, 0);
    const SingleRecipe c =
        parse(R"({"background": {"color_min": [0.1, 0.2, 0.3], "color_max": [0.4, 0.5, 0.6]}})");
    EXPECT_EQ(c.background.color.lo, (std::array<double, 3>{0.1, 0.2, 0.3}));
    EXPECT_EQ(c.background.color.hi, (std::array<double, 3>{0.4, 0.5, 0.6}));
    // A ground plane's albedo has its own default; the up vector is kept as given and used
    // normalised.
    const SingleRecipe g =
        parse(R"({"background": {"type": "ground"}, "elevation_deg": [0, 90], "up": [0, 0, 2]})");
    EXPECT_EQ(g.background.type, BackgroundType::Ground);
    EXPECT_EQ(g.background.color.lo, (std::array<double, 3>{0.2, 0.2, 0.2}));
    EXPECT_EQ(g.background.color.hi, (std::array<double, 3>{0.8, 0.8, 0.8}));
    EXPECT_EQ(g.up, Vec3(0, 0, 2));
    EXPECT_EQ(g.up_unit(), Vec3::UnitZ());
    // What fuzz_recipe found: an up of [0, 1, 1] normalised at parse time did not survive
    // to_json → parse (normalising twice moves the last bit); kept as given, it does.
    const SingleRecipe tilted = parse(R"({"up": [0, 1, 1]})");
    EXPECT_EQ(to_json(parse_single_recipe(to_json(tilted), "again.json")), to_json(tilted));
    EXPECT_NEAR(tilted.up_unit().norm(), 1.0, 1e-15);
}

TEST(SingleRecipe, PresetAtAnotherSizeScalesK) {
    const Camera ycbv = ycbv_camera();
    const SingleRecipe half =
        parse(R"({"camera": {"preset": "ycbv", "width": 320, "height": 240}})");
    EXPECT_EQ(half.camera.width, 320);
    EXPECT_EQ(half.camera.height, 240);
    EXPECT_DOUBLE_EQ(half.camera.fx(), ycbv.fx() * 320 / 640);
    EXPECT_DOUBLE_EQ(half.camera.fy(), ycbv.fy() * 240 / 480);
    EXPECT_DOUBLE_EQ(half.camera.cx(), ycbv.cx() * 320 / 640);
    EXPECT_DOUBLE_EQ(half.camera.cy(), ycbv.cy() * 240 / 480);
    EXPECT_EQ(half.camera.K(2, 2), 1.0);
    EXPECT_EQ(half.camera.K(0, 1), 0.0);

    // Each axis scales with its own size.
    const SingleRecipe wide = parse(R"({"camera": {"width": 1280, "height": 480}})");
    EXPECT_DOUBLE_EQ(wide.camera.fx(), ycbv.fx() * 2);
    EXPECT_DOUBLE_EQ(wide.camera.cx(), ycbv.cx() * 2);
    EXPECT_DOUBLE_EQ(wide.camera.fy(), ycbv.fy());
    EXPECT_DOUBLE_EQ(wide.camera.cy(), ycbv.cy());

    // The preset's own size changes nothing.
    EXPECT_EQ(parse(R"({"camera": {"width": 640, "height": 480}})").camera.K, ycbv.K);
}

TEST(SingleRecipe, ExplicitK) {
    const SingleRecipe r =
        parse(R"({"camera": {"K": [500, 0, 160, 0, 510, 120, 0, 0, 1], "width": 320,
                             "height": 240}})");
    EXPECT_EQ(r.camera.fx(), 500);
    EXPECT_EQ(r.camera.fy(), 510);
    EXPECT_EQ(r.camera.cx(), 160);
    EXPECT_EQ(r.camera.cy(), 120);
    EXPECT_EQ(r.camera.width, 320);
    EXPECT_EQ(r.camera.height, 240);
    expect_error(R"({"camera": {"K": [500, 0, 160, 0, 510, 120, 0, 0, 1]}})",
                 "camera.K needs width and height");
    expect_error(R"({"camera": {"K": [500, 1, 160, 0, 510, 120, 0, 0, 1], "width": 4,
                                "height": 4}})",
                 "camera.K must be [fx, 0, cx, 0, fy, cy, 0, 0, 1]");
    expect_error(R"({"camera": {"K": [-500, 0, 160, 0, 510, 120, 0, 0, 1], "width": 4,
                                "height": 4}})",
                 "camera.K must be");
    expect_error(R"({"camera": {"K": [1, 2, 3], "width": 4, "height": 4}})",
                 "camera.K is an array, expected 9 numbers");
    expect_error(R"({"camera": {"K": [1, 0, 0, 0, 1, 0, 0, 0, "1"], "width": 4, "height": 4}})",
                 "camera.K has a non-number");
}

// "A typo never falls back to a default silently" (scenes/README.md): an unknown preset beside
// an explicit K is ignored today instead of reported.
TEST(SingleRecipe, UnknownPresetBesideKIsAnError) {
    expect_error(R"({"camera": {"preset": "kinect", "K": [500, 0, 160, 0, 510, 120, 0, 0, 1],
                                "width": 320, "height": 240}})",
                 "camera.preset is 'kinect'");
}

TEST(SingleRecipe, UnknownKeysNameTheirDottedPath) {
    expect_error(R"({"view": 10})", "unknown key 'view'");
    expect_error(R"({"lights": {"cnt": 2}})", "unknown key 'lights.cnt'");
    expect_error(R"({"camera": {"fov": 60}})", "unknown key 'camera.fov'");
    expect_error(R"({"background": {"colour_min": [0, 0, 0]}})",
                 "unknown key 'background.colour_min'");
    expect_error(R"({"environment": {"map": "x"}})", "unknown key 'environment.map'");
}

TEST(SingleRecipe, WrongTypes) {
    expect_error("[]", "is an array, expected an object");
    expect_error(R"({"views": "10"})", "views is a string, expected an integer");
    expect_error(R"({"views": 10.5})", "views is 10.5, expected an integer");
    expect_error(R"({"lights": 3})", "lights is a number, expected an object");
    expect_error(R"({"distance": "far"})", "distance is a string, expected a number or [lo, hi]");
    expect_error(R"({"distance": [1, 2, 3]})", "distance is an array, expected a number or");
    expect_error(R"({"split": 1})", "split is a number, expected a string");
    expect_error(R"({"up": [0, 1]})", "up has 2 numbers, expected 3");
    expect_error(R"({"up": [0, "1", 0]})", "up[1] is a string, expected a number");
    expect_error(R"({"depth_scale": "0.1"})", "depth_scale is a string, expected a number");
    expect_error(R"({"camera": {"preset": "kinect"}})", "camera.preset is 'kinect'");
    expect_error(R"({"lights": {"type": "spot"}})",
                 "lights.type is 'spot', expected 'rect' or 'point'");
    expect_error(R"({"background": {"type": "sky"}})", "background.type is 'sky'");
}

TEST(SingleRecipe, OutOfRangeValues) {
    expect_error(R"({"views": 0})", "views must be at least 1");
    expect_error(R"({"views_per_scene": 0})", "views_per_scene must be in [1, 1000000]");
    expect_error(R"({"distance": [0, 5]})", "distance must be positive");
    expect_error(R"({"distance": -1})", "distance must be positive");
    expect_error(R"({"distance": [5, 3]})", "distance is [5.0, 3.0]: lo is above hi");
    expect_error(R"({"elevation_deg": [-95, 10]})",
                 "elevation_deg must lie within [-90, 90] degrees");
    expect_error(R"({"elevation_deg": [0, 90.5]})", "elevation_deg must lie within [-90, 90]");
    expect_error(R"({"lights": {"elevation_deg": [10, 91]}})",
                 "lights.elevation_deg must lie within [-90, 90]");
    expect_error(R"({"roll_deg": [-181, 0]})", "roll_deg must lie within [-180, 180] degrees");
    expect_error(R"({"lights": {"count": [1, 2.5]}})",
                 "lights.count must be whole numbers in [0, 64]");
    expect_error(R"({"lights": {"count": 65}})", "lights.count must be whole numbers");
    expect_error(R"({"lights": {"distance": 0}})", "lights.distance must be positive");
    expect_error(R"({"lights": {"power": [-1, 1]}})", "lights.power must not be negative");
    expect_error(R"({"lights": {"color_min": [0.5, 0.5, 0.5], "color_max": [1, 0.4, 1]}})",
                 "lights.color_min is above color_max in channel 1");
    expect_error(R"({"background": {"color_min": [-0.1, 0, 0]}})",
                 "background.color_min and color_max must not be negative");
    expect_error(R"({"up": [0, 0, 0]})", "up must not be zero");
    expect_error(R"({"rgb": "tiff"})", "rgb must be 'jpg' or 'png'");
    expect_error(R"({"seed": -1})", "seed is -1, expected a non-negative integer");
    expect_error(R"({"seed": 1.5})", "seed is 1.5, expected a non-negative integer");
    expect_error(R"({"spp": 0})", "spp must be in [1, 65536]");
    expect_error(R"({"max_depth": 65})", "max_depth must be in [1, 64]");
    expect_error(R"({"depth_scale": 0})", "depth_scale must be positive");
    expect_error(R"({"clamp_indirect": -1})", "clamp_indirect must not be negative");
    expect_error(R"({"pixel_filter": {"type": "gaussian"}})",
                 "pixel_filter.type must be 'box' or 'blackman_harris'");
    expect_error(R"({"pixel_filter": {"type": "box", "width": 1.5}})",
                 "pixel_filter.width of the box filter must be 1");
    expect_error(R"({"pixel_filter": {"type": "blackman_harris", "width": 4}})",
                 "pixel_filter.width must be in (0, 3] pixels");
    expect_error(R"({"pixel_filter": {"width": 1.5}})", "pixel_filter.type");
    expect_error(R"({"pixel_filter": {"type": "box", "radius": 1}})", "radius");
    expect_error(R"({"adaptive_sampling": {"min_spp": 8}})",
                 "missing adaptive_sampling.noise_threshold");
    expect_error(R"({"adaptive_sampling": {"noise_threshold": 0}})",
                 "adaptive_sampling.noise_threshold must be in (0, 1]");
    expect_error(R"({"adaptive_sampling": {"noise_threshold": 0.01, "min_spp": 128}})",
                 "adaptive_sampling.min_spp must be in [2, spp] (spp = 64)");
    expect_error(R"({"adaptive_sampling": {"noise_threshold": 0.01, "min_spp": 1}})",
                 "a pixel needs two samples for a variance");
    expect_error(R"({"adaptive_sampling": {"noise_threshold": 0.01, "max_spp": 9}})", "max_spp");
    expect_error(R"({"adaptive_sampling": {"noise_threshold": 0.01, "error": "image"}})",
                 "adaptive_sampling.error must be 'pixel' or 'frame'");
    expect_error(R"({"adaptive_sampling": {"noise_threshold": 2}})",
                 "adaptive_sampling.noise_threshold must be in (0, 1]");
    expect_error(R"({"adaptive_sampling": {"noise_threshold": 300, "error": "frame"}})",
                 "adaptive_sampling.noise_threshold must be in (0, 255] 8-bit levels");
    expect_error(R"({"split": "../x"})", "split must be a plain folder name");
    expect_error(R"({"camera": {"width": 320}})", "camera.width and height must both be positive");
    expect_error(R"({"camera": {"width": 20000, "height": 10}})",
                 "camera.width and height must be at most 16384");
    expect_error(R"({"environment": {"radiance": -1}})",
                 "environment.radiance must not be negative");
}

TEST(SingleRecipe, BackgroundFolderAndGroundPlaneRules) {
    expect_error(R"({"background": {"type": "images"}})",
                 "background.folder is required for background type 'images'");
    expect_error(R"({"background": {"type": "constant", "folder": "bg"}})",
                 "background.folder is only used by background type 'images'");
    // The default elevation range reaches below the horizon, which a ground plane forbids.
    expect_error(R"({"background": {"type": "ground"}})",
                 "elevation_deg must be at least 0 with a ground plane");
    expect_error(R"({"background": {"type": "ground"}, "elevation_deg": [-1, 90]})",
                 "elevation_deg must be at least 0 with a ground plane");
    EXPECT_NO_THROW(parse(R"({"background": {"type": "ground"}, "elevation_deg": [0, 90]})"));
}

TEST(SingleRecipe, RelativeFoldersResolveAgainstTheRecipe) {
    io_test::TempDir dir;
    const std::string source = dir / "recipes/r.json";
    const SingleRecipe r =
        parse_single_recipe(parse_json(R"({"background": {"type": "images", "folder": "../bg"},
                       "environment": {"maps": "/abs/maps"}})",
                                       source),
                            source);
    const std::string expected =
        std::filesystem::weakly_canonical(std::filesystem::path(dir.path()) / "bg").string();
    EXPECT_EQ(r.background.images_folder, expected);
    EXPECT_EQ(r.environment.maps_folder, "/abs/maps");
}

TEST(SingleRecipe, ToJsonIsStable) {
    io_test::TempDir dir;
    const std::string source = dir / "r.json";
    const char* const texts[] = {
        "{}",
        R"({"views": 7, "distance": 4, "camera": {"width": 320, "height": 240},
            "lights": {"type": "point", "count": [0, 2], "color_min": [0.5, 0.6, 0.7]},
            "environment": {"maps": "maps", "map_strength": [1, 2]},
            "background": {"type": "images", "folder": "bg"},
            "roll_deg": [-10, 10], "rgb": "png", "seed": 18446744073709551615,
            "up": [0, 0, 3], "depth_scale": 0.25, "clamp_indirect": 0,
            "pixel_filter": {"type": "blackman_harris", "width": 1.5},
            "adaptive_sampling": {"noise_threshold": 0.02, "min_spp": 8}})",
        R"({"camera": {"K": [500, 0, 160.5, 0, 510, 120.25, 0, 0, 1], "width": 321,
                       "height": 241}, "background": {"type": "ground"},
            "elevation_deg": [0, 60]})",
    };
    for (const char* text : texts) {
        SCOPED_TRACE(text);
        const SingleRecipe a = parse_single_recipe(parse_json(text, source), source);
        const Json ja = to_json(a);
        // No `source`; folders absolute.
        EXPECT_FALSE(ja.contains("source"));
        const SingleRecipe b = parse_single_recipe(ja, source);
        const Json jb = to_json(b);
        EXPECT_EQ(dump_python_json(ja), dump_python_json(jb));
        // Parsing the JSON from somewhere else gives the same recipe: nothing is relative.
        const SingleRecipe c = parse_single_recipe(ja, "/elsewhere/r.json");
        EXPECT_EQ(dump_python_json(to_json(c)), dump_python_json(ja));
    }
}

// The box is the default and is not written, so a dataset's recipe from before the key existed
// (its run.json) reads back to the same JSON; another filter is written with its width.
TEST(SingleRecipe, PixelFilterDefaultsToTheBoxAndIsWrittenOnlyWhenOther) {
    EXPECT_EQ(parse("{}").pixel_filter, "box");
    EXPECT_FALSE(to_json(parse("{}")).contains("pixel_filter"));
    EXPECT_FALSE(to_json(parse(R"({"pixel_filter": {"type": "box"}})")).contains("pixel_filter"));
    const SingleRecipe bh = parse(R"({"pixel_filter": {"type": "blackman_harris"}})");
    EXPECT_EQ(bh.pixel_filter, "blackman_harris");
    EXPECT_EQ(bh.pixel_filter_width, 3.0);  // Cycles' default (its filter_width 1.5, doubled)
    EXPECT_EQ(to_json(bh)["pixel_filter"], Json({{"type", "blackman_harris"}, {"width", 3.0}}));
}

// Off by default and then not written, as the pixel filter; on, it is written with min_spp.
TEST(SingleRecipe, AdaptiveSamplingIsOffByDefaultAndWrittenOnlyWhenOn) {
    EXPECT_EQ(parse("{}").noise_threshold, 0);
    EXPECT_FALSE(to_json(parse("{}")).contains("adaptive_sampling"));
    const SingleRecipe on =
        parse(R"({"spp": 256, "adaptive_sampling": {"noise_threshold": 0.01}})");
    EXPECT_EQ(on.noise_threshold, 0.01);
    EXPECT_EQ(on.adaptive_min_spp, 16);
    EXPECT_EQ(to_json(on)["adaptive_sampling"], Json({{"noise_threshold", 0.01}, {"min_spp", 16}}));
    EXPECT_EQ(
        parse(R"({"adaptive_sampling": {"noise_threshold": 0.05, "min_spp": 4}})").adaptive_min_spp,
        4);
    EXPECT_EQ(on.adaptive_error, "pixel");
    // The frame measure's threshold is in 8-bit levels, above the pixel measure's range.
    const SingleRecipe frame =
        parse(R"({"adaptive_sampling": {"noise_threshold": 2, "error": "frame"}})");
    EXPECT_EQ(frame.adaptive_error, "frame");
    EXPECT_EQ(frame.noise_threshold, 2);
    EXPECT_EQ(to_json(frame)["adaptive_sampling"],
              Json({{"noise_threshold", 2.0}, {"min_spp", 16}, {"error", "frame"}}));
    EXPECT_EQ(parse(to_json(frame).dump()).adaptive_error, "frame");
}

TEST(SingleRecipe, ShippedRecipeParses) {
    const std::string path = std::string(OV9D_SOURCE_DIR) + "/scenes/oo3d9d_single.json";
    const SingleRecipe r = read_single_recipe(path);
    EXPECT_EQ(r.source, path);
    EXPECT_EQ(r.views, 1000);
    expect_range(r.distance, 3, 5);
    expect_range(r.elevation_deg, -90, 90);
    EXPECT_EQ(r.camera.K, ycbv_camera().K);
    EXPECT_EQ(r.camera.width, 640);
    EXPECT_EQ(r.camera.height, 480);
    EXPECT_EQ(r.rgb, "jpg");
    // The shipped recipe spells out the defaults: OO3D-9D's recipe.
    EXPECT_EQ(dump_python_json(to_json(r)), dump_python_json(to_json(parse("{}"))));
}

TEST(SingleRecipe, ReadNamesAMissingOrBrokenFile) {
    io_test::TempDir dir;
    EXPECT_THROW(read_single_recipe(dir / "missing.json"), Error);
    io_test::put_file(dir / "broken.json", R"({"views": )");
    try {
        read_single_recipe(dir / "broken.json");
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "broken.json");
    }
    io_test::put_file(dir / "typo.json", R"({"veiws": 3})");
    try {
        read_single_recipe(dir / "typo.json");
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "typo.json");
        EXPECT_NE(e.reason().find("unknown key 'veiws'"), std::string::npos) << e.reason();
    }
}

}  // namespace
}  // namespace ov9d
