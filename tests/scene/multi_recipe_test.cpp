// The multi-object recipe: BlenderProc's defaults for missing keys, every error path with the
// key path it names, paths resolved against the recipe, the image slots of BOP's folders, and a
// to_json that parses back to itself and spells out every default.
#include "ov9d/scene/multi_recipe.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../io/io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

const char* const kSource = "/recipes/multi.json";

MultiRecipe parse(const std::string& text) {
    return parse_multi_recipe(parse_json(text, kSource), kSource);
}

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

TEST(MultiRecipe, MissingKeysTakeBlenderProcsDefaults) {
    const MultiRecipe r = parse("{}");
    EXPECT_EQ(r.source, kSource);
    EXPECT_EQ(r.split, "train");
    EXPECT_EQ(r.scenes, 1000);
    EXPECT_EQ(r.images_per_folder, 1000);
    EXPECT_EQ(r.camera.K, ycbv_camera().K);
    EXPECT_EQ(r.camera.width, 640);
    expect_range(r.objects.count, 5, 20);
    EXPECT_EQ(r.distractors.objects, "");
    expect_range(r.distractors.count, 0, 0);
    expect_range(r.materials.roughness, 0, 1);
    expect_range(r.materials.specular, 0, 1);
    // sample_pose_func: min ∈ U([-0.3, -0.3, 0], [-0.2, -0.2, 0]), max ∈ U([0.2, 0.2, 0.4],
    // [0.3, 0.3, 0.6]) m.
    expect_range(r.placement.min_mm[0], -300, -200);
    expect_range(r.placement.min_mm[1], -300, -200);
    expect_range(r.placement.min_mm[2], 0, 0);
    expect_range(r.placement.max_mm[0], 200, 300);
    expect_range(r.placement.max_mm[2], 400, 600);
    EXPECT_EQ(r.placement.max_attempts, 1000);
    // enable_rigidbody and simulate_physics_and_fix_final_poses as the scripts call them.
    EXPECT_EQ(r.physics.collision_margin_mm, 1);
    EXPECT_EQ(r.physics.friction, 100);
    EXPECT_EQ(r.physics.linear_damping, 0.99);
    EXPECT_EQ(r.physics.angular_damping, 0.99);
    EXPECT_EQ(r.physics.substeps_per_frame, 20);
    EXPECT_EQ(r.physics.solver_iterations, 25);
    EXPECT_EQ(r.physics.min_time_s, 3);
    EXPECT_EQ(r.physics.max_time_s, 10);
    EXPECT_EQ(r.physics.check_interval_s, 1);
    EXPECT_EQ(r.physics.rest_speed_mm_s, 10);
    EXPECT_EQ(r.physics.rest_angular_speed_rad_s, 0.1);
    EXPECT_DOUBLE_EQ(r.physics.time_step_s(), 1.0 / 480);
    // Blender's 2 m plane primitive: scale 2 for floor and walls, 3 for the light panel.
    EXPECT_EQ(r.room.floor_size_mm, 4000);
    EXPECT_EQ(r.room.wall_height_mm, 4000);
    EXPECT_EQ(r.room.textures_folder, "");
    EXPECT_EQ(r.room.procedural.kinds.size(), 4u);
    EXPECT_EQ(r.lights.ceiling.size_mm, 6000);
    EXPECT_EQ(r.lights.ceiling.height_mm, 10000);
    expect_range(r.lights.ceiling.strength, 3, 6);
    EXPECT_EQ(r.lights.ceiling.color.lo, (std::array<double, 3>{0.5, 0.5, 0.5}));
    EXPECT_EQ(r.lights.point.power_w, 200);
    expect_range(r.lights.point.shell.radius_mm, 1000, 1500);
    expect_range(r.lights.point.shell.elevation_deg, 5, 89);
    EXPECT_EQ(r.lights.point.shell.sampling, ElevationSampling::BlenderProc);
    EXPECT_EQ(r.captures.count, 5);
    EXPECT_EQ(r.captures.center, ShellCenter::Origin);
    EXPECT_EQ(r.captures.poi, PoiChoice::Central);
    EXPECT_EQ(r.captures.poi_subset, 15);
    expect_range(r.captures.shell.radius_mm, 440, 1420);
    expect_range(r.captures.shell.elevation_deg, 5, 89);
    expect_range(r.captures.roll_deg, -180, 180);
    EXPECT_EQ(r.captures.min_obstacle_distance_mm, 300);
    EXPECT_EQ(r.captures.min_visible_objects, 1);
    EXPECT_EQ(r.captures.min_visible_fraction, 0.1);
    EXPECT_EQ(r.captures.max_attempts, 1000);
    EXPECT_EQ(r.spp, 64);
    EXPECT_EQ(r.depth_scale, 0.1);
    EXPECT_EQ(r.rgb, "jpg");
    EXPECT_EQ(r.seed, 0u);
}

TEST(MultiRecipe, GivenValuesAreKept) {
    const MultiRecipe r = parse(R"({
        "scenes": 3, "images_per_folder": 6, "captures": {"count": 2, "center": "poi",
        "poi": "random", "radius_mm": 800, "elevation_sampling": "area", "roll_deg": 0},
        "placement": {"min_mm": [-100, [-50, -40], 10], "max_mm": [100, 50, 200]},
        "room": {"procedural": {"kinds": ["wood", "checker"], "checker_squares": 4}},
        "lights": {"point": {"power_w": 50, "elevation_sampling": "uniform"}},
        "camera": {"width": 320, "height": 240}, "rgb": "png", "seed": 9})");
    EXPECT_EQ(r.scenes, 3);
    EXPECT_EQ(r.images_per_folder, 6);
    EXPECT_EQ(r.captures.count, 2);
    EXPECT_EQ(r.captures.center, ShellCenter::Poi);
    EXPECT_EQ(r.captures.poi, PoiChoice::Random);
    expect_range(r.captures.shell.radius_mm, 800, 800);
    EXPECT_EQ(r.captures.shell.sampling, ElevationSampling::Area);
    expect_range(r.placement.min_mm[0], -100, -100);
    expect_range(r.placement.min_mm[1], -50, -40);
    expect_range(r.placement.max_mm[2], 200, 200);
    ASSERT_EQ(r.room.procedural.kinds.size(), 2u);
    EXPECT_EQ(r.room.procedural.kinds[0], ProceduralKind::Wood);
    expect_range(r.room.procedural.checker_squares, 4, 4);
    EXPECT_EQ(r.lights.point.power_w, 50);
    EXPECT_EQ(r.lights.point.shell.sampling, ElevationSampling::Uniform);
    EXPECT_DOUBLE_EQ(r.camera.fx(), ycbv_camera().fx() / 2);
    EXPECT_EQ(r.rgb, "png");
    EXPECT_EQ(r.seed, 9u);
}

TEST(MultiRecipe, UnknownKeysNameTheirPath) {
    expect_error(R"({"scene": 3})", "unknown key 'scene'");
    expect_error(R"({"captures": {"radius": [1, 2]}})", "unknown key 'captures.radius'");
    expect_error(R"({"lights": {"point": {"energy": 100}}})", "unknown key 'lights.point.energy'");
    expect_error(R"({"physics": {"fricton": 1}})", "unknown key 'physics.fricton'");
    expect_error(R"({"room": {"procedural": {"size": 64}}})", "unknown key 'room.procedural.size'");
}

TEST(MultiRecipe, WrongTypesAndNames) {
    expect_error("[]", "is an array, expected an object");
    expect_error(R"({"scenes": "10"})", "scenes is a string, expected an integer");
    expect_error(R"({"objects": {"count": "many"}})",
                 "objects.count is a string, expected a number or [lo, hi]");
    expect_error(R"({"placement": {"min_mm": [0, 0]}})",
                 "placement.min_mm is an array, expected 3 ranges (x, y, z)");
    expect_error(R"({"placement": {"min_mm": [0, [1, 2, 3], 0]}})",
                 "placement.min_mm[1] is an array, expected a number or [lo, hi]");
    expect_error(R"({"captures": {"center": "object"}})",
                 "captures.center is 'object', expected 'origin' or 'poi'");
    expect_error(R"({"captures": {"poi": "first"}})",
                 "captures.poi is 'first', expected 'central' or 'random'");
    expect_error(R"({"captures": {"elevation_sampling": "cosine"}})",
                 "captures.elevation_sampling is 'cosine', expected 'blenderproc', 'area' or "
                 "'uniform'");
    expect_error(R"({"room": {"procedural": {"kinds": ["marble"]}}})",
                 "room.procedural.kinds has 'marble', expected 'checker'");
    expect_error(R"({"room": {"procedural": {"kinds": []}}})",
                 "room.procedural.kinds is an array, expected a non-empty array");
    expect_error(R"({"room": {"procedural": {"kinds": ["wood", "wood"]}}})",
                 "room.procedural.kinds names 'wood' twice");
    expect_error(R"({"camera": {"preset": "kinect"}})", "camera.preset is 'kinect'");
}

TEST(MultiRecipe, OutOfRangeValuesNameTheKey) {
    expect_error(R"({"scenes": 0})", "scenes must be in [1, 10000000]");
    expect_error(R"({"objects": {"count": [0, 3]}})",
                 "objects.count must be whole numbers in [1, 1000]");
    expect_error(R"({"objects": {"count": [5, 2]}})", "objects.count is [5.0, 2.0]: lo is above");
    expect_error(R"({"objects": {"count": [2, 3.5]}})", "objects.count must be whole numbers");
    expect_error(R"({"distractors": {"count": 3}})", "distractors.count needs distractors.objects");
    expect_error(R"({"distractors": {"objects": "more"}})",
                 "distractors.objects is unused while distractors.count is 0");
    expect_error(R"({"materials": {"roughness": [0, 1.5]}})",
                 "materials.roughness must lie within [0, 1]");
    expect_error(R"({"materials": {"specular": -0.1}})", "materials.specular must lie within");
    expect_error(R"({"placement": {"min_mm": [[-300, 250], -300, 0]}})",
                 "placement.min_mm reaches above max_mm along x");
    expect_error(R"({"placement": {"max_mm": [300, 2500, 600]}})",
                 "placement.max_mm reaches outside the room's floor along y");
    expect_error(R"({"placement": {"min_mm": [-2100, -300, 0]}})",
                 "placement.min_mm reaches outside the room's floor along x");
    expect_error(R"({"placement": {"min_mm": [-300, -300, -10]}})",
                 "placement.min_mm reaches below the floor (z < 0)");
    expect_error(R"({"placement": {"max_mm": [300, 300, 4500]}})",
                 "placement.max_mm reaches above the walls (room.wall_height_mm)");
    expect_error(R"({"placement": {"max_attempts": 0}})",
                 "placement.max_attempts must be in [1, 1000000]");
    expect_error(R"({"physics": {"friction": -1}})", "physics.friction must not be negative");
    expect_error(R"({"physics": {"linear_damping": 1.5}})",
                 "physics.linear_damping must lie within [0, 1]");
    expect_error(R"({"physics": {"min_time_s": 12}})", "physics.max_time_s is below min_time_s");
    expect_error(R"({"physics": {"substeps_per_frame": 0}})",
                 "physics.substeps_per_frame must be in [1, 1000]");
    expect_error(R"({"physics": {"check_interval_s": 0}})",
                 "physics.check_interval_s must be positive");
    expect_error(R"({"room": {"floor_size_mm": 0}})", "room.floor_size_mm must be positive");
    expect_error(R"({"room": {"procedural": {"checker_squares": [2, 5]}}})",
                 "room.procedural.checker_squares must be even");
    expect_error(R"({"room": {"procedural": {"size_px": 8}}})",
                 "room.procedural.size_px must be in [16, 4096]");
    expect_error(R"({"room": {"procedural": {"grout_fraction": 0.6}}})",
                 "room.procedural.grout_fraction must lie within [0, 0.5]");
    expect_error(R"({"room": {"procedural": {"size_px": 16, "tile_count": 20}}})",
                 "room.procedural.size_px must be at least checker_squares and tile_count");
    expect_error(R"({"lights": {"ceiling": {"strength": [-1, 2]}}})",
                 "lights.ceiling.strength must not be negative");
    expect_error(R"({"lights": {"point": {"power_w": -5}}})",
                 "lights.point.power_w must not be negative");
    expect_error(R"({"lights": {"point": {"color_min": [0.5, 2, 0.5]}}})",
                 "lights.point.color_min is above color_max in channel 1");
    expect_error(R"({"captures": {"radius_mm": [0, 10]}})", "captures.radius_mm must be positive");
    expect_error(R"({"captures": {"elevation_deg": [-10, 80]}})",
                 "captures.elevation_deg must lie within [0, 90] degrees");
    expect_error(R"({"captures": {"elevation_deg": [0, 80]}})",
                 "captures.elevation_deg must be above 0 with elevation_sampling 'blenderproc'");
    EXPECT_NO_THROW(parse(R"({"captures": {"elevation_deg": [0, 90],
                                           "elevation_sampling": "area"}})"));
    expect_error(R"({"captures": {"roll_deg": 200}})",
                 "captures.roll_deg must lie within [-180, 180] degrees");
    expect_error(R"({"captures": {"min_visible_objects": 6}})",
                 "captures.min_visible_objects must be in [0, objects.count's lower end]");
    expect_error(R"({"captures": {"min_visible_fraction": 1.1}})",
                 "captures.min_visible_fraction must lie within [0, 1]");
    expect_error(R"({"captures": {"min_obstacle_distance_mm": -1}})",
                 "captures.min_obstacle_distance_mm must not be negative");
    expect_error(R"({"captures": {"count": 3}})",
                 "images_per_folder must be a multiple of captures.count (3)");
    expect_error(R"({"scenes": 10000000, "captures": {"count": 1000},
                     "images_per_folder": 1000})",
                 "scenes times captures.count must fit");
    expect_error(R"({"spp": 0})", "spp must be in [1, 65536]");
    expect_error(R"({"rgb": "tiff"})", "rgb must be 'jpg' or 'png'");
    expect_error(R"({"split": ".hidden"})", "split must be a plain folder name");
}

TEST(MultiRecipe, PathsResolveAgainstTheRecipe) {
    io_test::TempDir dir;
    const std::string source = dir / "recipes/multi.json";
    const MultiRecipe r = parse_multi_recipe(parse_json(R"({"room": {"textures": "../textures"},
                       "distractors": {"objects": "/sets/distractors", "count": [1, 2]}})",
                                                        source),
                                             source);
    EXPECT_EQ(
        r.room.textures_folder,
        std::filesystem::weakly_canonical(std::filesystem::path(dir.path()) / "textures").string());
    EXPECT_EQ(r.distractors.objects, "/sets/distractors");
    expect_range(r.distractors.count, 1, 2);
}

TEST(MultiRecipe, ImageSlotsFillBopFoldersInOrder) {
    const MultiRecipe bop = parse("{}");  // 5 captures, 1000 images per folder
    EXPECT_EQ(image_slot(bop, 0, 0).folder, 0);
    EXPECT_EQ(image_slot(bop, 0, 4).im_id, 4);
    EXPECT_EQ(image_slot(bop, 199, 4).folder, 0);
    EXPECT_EQ(image_slot(bop, 199, 4).im_id, 999);
    EXPECT_EQ(image_slot(bop, 200, 0).folder, 1);
    EXPECT_EQ(image_slot(bop, 200, 0).im_id, 0);
    EXPECT_EQ(image_slot(bop, 999, 3).folder, 4);
    EXPECT_EQ(image_slot(bop, 999, 3).im_id, 998);
    // One folder per scene.
    const MultiRecipe each = parse(R"({"images_per_folder": 5})");
    EXPECT_EQ(image_slot(each, 7, 2).folder, 7);
    EXPECT_EQ(image_slot(each, 7, 2).im_id, 2);
    EXPECT_THROW(image_slot(each, 1000, 0), Error);
    EXPECT_THROW(image_slot(each, 0, 5), Error);
    EXPECT_THROW(image_slot(each, -1, 0), Error);
}

TEST(MultiRecipe, ToJsonIsStableAndComplete) {
    io_test::TempDir dir;
    const std::string source = dir / "r.json";
    const char* const texts[] = {
        "{}",
        R"({"scenes": 4, "images_per_folder": 4, "captures": {"count": 2, "center": "poi",
            "poi": "random", "elevation_deg": [0, 90], "elevation_sampling": "uniform"},
            "room": {"textures": "tex", "procedural": {"kinds": ["noise"], "size_px": 64}},
            "distractors": {"objects": "d", "count": [1, 3]}, "seed": 18446744073709551615,
            "placement": {"min_mm": [-10, -10, [0, 5]], "max_mm": [10, 10, 30]},
            "physics": {"friction": 0.5, "max_time_s": 4}, "lights": {"point": {"power_w": 0}},
            "camera": {"K": [500, 0, 160.5, 0, 510, 120.25, 0, 0, 1], "width": 321,
                       "height": 241}})",
    };
    for (const char* text : texts) {
        SCOPED_TRACE(text);
        const MultiRecipe a = parse_multi_recipe(parse_json(text, source), source);
        const Json ja = to_json(a);
        EXPECT_FALSE(ja.contains("source"));
        const Json jb = to_json(parse_multi_recipe(ja, source));
        EXPECT_EQ(dump_python_json(ja), dump_python_json(jb));
        const Json jc = to_json(parse_multi_recipe(ja, "/elsewhere/r.json"));
        EXPECT_EQ(dump_python_json(jc), dump_python_json(ja));
    }
    // Every key the parser reads is written: an empty recipe's JSON names them all.
    const Json defaults = to_json(parse("{}"));
    for (const char* key :
         {"split", "scenes", "images_per_folder", "camera", "objects", "distractors", "materials",
          "placement", "physics", "room", "lights", "captures", "spp", "max_depth",
          "clamp_indirect", "depth_scale", "rgb", "seed"})
        EXPECT_TRUE(defaults.contains(key)) << key;
    EXPECT_EQ(defaults["physics"].size(), 14u);
    EXPECT_EQ(defaults["captures"].size(), 12u);
    EXPECT_EQ(defaults["room"]["procedural"].size(), 10u);
    EXPECT_EQ(defaults["lights"]["point"].size(), 6u);
}

TEST(MultiRecipe, ShippedRecipeSpellsOutTheDefaults) {
    const std::string path = std::string(OV9D_SOURCE_DIR) + "/scenes/oo3d9d_multi.json";
    const MultiRecipe r = read_multi_recipe(path);
    EXPECT_EQ(r.source, path);
    EXPECT_EQ(dump_python_json(to_json(r)), dump_python_json(to_json(parse("{}"))));
}

TEST(MultiRecipe, ReadNamesAMissingOrBrokenFile) {
    io_test::TempDir dir;
    EXPECT_THROW(read_multi_recipe(dir / "missing.json"), Error);
    io_test::put_file(dir / "typo.json", R"({"captures": {"cuont": 3}})");
    try {
        read_multi_recipe(dir / "typo.json");
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "typo.json");
        EXPECT_NE(e.reason().find("unknown key 'captures.cuont'"), std::string::npos) << e.reason();
    }
}

}  // namespace
}  // namespace ov9d
