// The command line as a user meets it: help, version, errors, `ov9d info`.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace ov9d::test {
namespace {

using nlohmann::json;
const std::string kData = OV9D_TEST_DATA;
const std::string kExamples = std::string(OV9D_SOURCE_DIR) + "/examples/objects";

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

TEST(Cli, VersionAndHelpWithExamples) {
    CliResult v = run_ov9d("--version");
    EXPECT_EQ(v.exit_code, 0);
    EXPECT_EQ(v.out, std::string("ov9d ") + OV9D_VERSION + "\n");

    CliResult h = run_ov9d("--help");
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_NE(h.out.find("info"), std::string::npos);
    EXPECT_NE(h.out.find("Examples:"), std::string::npos);
    EXPECT_NE(h.out.find("ov9d merge /tmp/units/unit_*"), std::string::npos);

    CliResult ih = run_ov9d("info --help");
    EXPECT_EQ(ih.exit_code, 0);
    EXPECT_NE(ih.out.find("ov9d info --unit m tests/data/meshes/fuze.obj"), std::string::npos);
}

TEST(Cli, NoSubcommandOrUnknownOptionFails) {
    EXPECT_NE(run_ov9d("").exit_code, 0);
    CliResult r = run_ov9d("info --bogus x");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("--bogus"), std::string::npos);
    CliResult u = run_ov9d("info --unit furlong " + quoted(kData + "/meshes/fuze.obj"));
    EXPECT_NE(u.exit_code, 0);
    EXPECT_NE(u.err.find("furlong"), std::string::npos);
}

TEST(Cli, MissingPathIsOneErrorLine) {
    CliResult r = run_ov9d("info /nonexistent/thing.obj");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "error: /nonexistent/thing.obj: no such file or directory\n");
    EXPECT_EQ(r.out, "");
}

TEST(Cli, InfoJsonOnFuzeInMetres) {
    CliResult r = run_ov9d("info --json --unit m " + quoted(kData + "/meshes/fuze.obj"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    json j = json::parse(r.out);
    ASSERT_EQ(j["objects"].size(), 1u);
    const json& o = j["objects"][0];
    EXPECT_EQ(o["name"], "fuze");
    EXPECT_EQ(o["textured"], true);
    EXPECT_GT(o["vertices"].get<int>(), 100);
    EXPECT_GT(o["triangles"].get<int>(), 100);
    // The assets README: 0.072 × 0.073 × 0.215 m.
    EXPECT_NEAR(o["bbox_size_mm"][0].get<double>(), 72.0, 1.0);
    EXPECT_NEAR(o["bbox_size_mm"][1].get<double>(), 73.0, 1.0);
    EXPECT_NEAR(o["bbox_size_mm"][2].get<double>(), 215.0, 1.0);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(o["bbox_min_mm"][k].get<double>(), -o["bbox_size_mm"][k].get<double>() / 2,
                    1e-6);
    const double diag =
        std::hypot(o["bbox_size_mm"][0].get<double>(), o["bbox_size_mm"][1].get<double>(),
                   o["bbox_size_mm"][2].get<double>());
    EXPECT_LE(o["diameter_mm"].get<double>(), diag + 1e-6);
    EXPECT_GT(o["diameter_mm"].get<double>(), 215.0);
}

// Every mesh of the assets README reports the extents given there (converted to mm), to one
// unit of the README's last digit.
TEST(Cli, InfoReportsTheReadmeExtentsOfEveryAssetMesh) {
    struct Case {
        const char* file;
        const char* unit;
        double scale;  // file units → mm for the expectation
        double x, y, z, tol;
    };
    const Case cases[] = {
        {"fuze.obj", "m", 1000, 0.072, 0.073, 0.215, 0.001},
        // The README's glTF rows ignore node transforms (Duck ~165 × 154 × 115, truck y 3.01);
        // glTF applies them, and an independent reader of the GLB (node matrices composed,
        // every vertex transformed) gives these extents.
        {"Duck.glb", "m", 1000, 1.6548, 1.5404, 1.1525, 0.001},
        {"CesiumMilkTruck.glb", "m", 1000, 4.8689, 2.5829, 2.7920, 0.001},
        {"bunny.ply", "m", 1000, 0.155, 0.153, 0.120, 0.001},
        {"cylinder.stl", "mm", 1, 2, 2, 8, 0.01},
        {"torus.STL", "mm", 1, 3, 3, 1, 0.01},
        {"plate_holes.STL", "mm", 1, 203, 305, 12.7, 1.0},
        {"BoxTextured.glb", "m", 1000, 1, 1, 1, 0.001},
        // The README says 62.6 × 39.2 × 29.5; the file's own vertices span 63.17 × 39.31 ×
        // 29.48 (checked with a 20-line STL reader: no degenerate or unused triangles), so the
        // README's x is off by 0.6 and ov9d reports the file.
        {"teapot.stl", "mm", 1, 63.17, 39.31, 29.48, 0.01},
    };
    for (const Case& c : cases) {
        CliResult r = run_ov9d(std::string("info --json --unit ") + c.unit + " " +
                               quoted(kData + "/meshes/" + c.file));
        ASSERT_EQ(r.exit_code, 0) << c.file << ": " << r.err;
        const json size = json::parse(r.out)["objects"][0]["bbox_size_mm"];
        EXPECT_NEAR(size[0].get<double>(), c.x * c.scale, c.tol * c.scale) << c.file;
        EXPECT_NEAR(size[1].get<double>(), c.y * c.scale, c.tol * c.scale) << c.file;
        EXPECT_NEAR(size[2].get<double>(), c.z * c.scale, c.tol * c.scale) << c.file;
    }
}

TEST(Cli, InfoOnTheExampleManifestListsItsObjects) {
    CliResult r = run_ov9d("info --json " + quoted(kExamples + "/objectset.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    json j = json::parse(r.out);
    ASSERT_EQ(j["objects"].size(), 4u);
    EXPECT_EQ(j["objects"][0]["name"], "bottle_001");
    EXPECT_EQ(j["objects"][0]["category"], "bottle");
    // can_001: cylinder 2 × 2 × 8 at scale_to_mm 15 → 30 × 30 × 120 mm.
    EXPECT_EQ(j["objects"][1]["name"], "can_001");
    EXPECT_NEAR(j["objects"][1]["bbox_size_mm"][2].get<double>(), 120.0, 0.2);
    // The table form names every object too.
    CliResult t = run_ov9d("info " + quoted(kExamples));
    ASSERT_EQ(t.exit_code, 0) << t.err;
    for (const char* name : {"bottle_001", "can_001", "duck_001", "teapot_001"})
        EXPECT_NE(t.out.find(name), std::string::npos) << name;
}

// The unit each mesh was read in, and where it came from, in both forms of `ov9d info`.
TEST(Cli, InfoShowsTheUnitAndWhereItCameFrom) {
    CliResult box = run_ov9d("info " + quoted(kData + "/meshes/BoxTextured.glb"));
    ASSERT_EQ(box.exit_code, 0) << box.err;
    EXPECT_EQ(box.err, "");
    EXPECT_NE(box.out.find("1000.0 × 1000.0 × 1000.0"), std::string::npos) << box.out;
    EXPECT_NE(box.out.find("unit: m (glTF: metres by specification)\n"), std::string::npos)
        << box.out;

    CliResult fuze = run_ov9d("info " + quoted(kData + "/meshes/fuze.obj"));
    ASSERT_EQ(fuze.exit_code, 0) << fuze.err;
    EXPECT_NE(fuze.out.find("0.1 × 0.1 × 0.2"), std::string::npos)
        << fuze.out;  // metres, read as mm
    EXPECT_NE(fuze.out.find("unit: mm (default; OBJ declares none)\n"), std::string::npos)
        << fuze.out;

    CliResult duck = run_ov9d("info --json " + quoted(kData + "/meshes/duck.dae"));
    ASSERT_EQ(duck.exit_code, 0) << duck.err;
    const json d = json::parse(duck.out)["objects"][0];
    EXPECT_EQ(d["unit"]["mm_per_unit"], 10.0);
    EXPECT_EQ(d["unit"]["description"], "unit: cm (COLLADA <unit meter=\"0.01\">)");
    EXPECT_EQ(d["unit"]["declared_mm_per_unit"], 10.0);
    EXPECT_EQ(d["unit"]["declared"], "COLLADA <unit meter=\"0.01\">");
    EXPECT_NEAR(d["bbox_size_mm"][0].get<double>(), 1654.784, 0.01);
    EXPECT_NEAR(d["bbox_size_mm"][1].get<double>(), 1540.406, 0.01);
    EXPECT_NEAR(d["bbox_size_mm"][2].get<double>(), 1152.534, 0.01);

    CliResult spider = run_ov9d("info --json " + quoted(kData + "/meshes/spider.fbx"));
    ASSERT_EQ(spider.exit_code, 0) << spider.err;
    const json sp = json::parse(spider.out)["objects"][0];
    EXPECT_EQ(sp["unit"]["description"], "unit: cm (FBX UnitScaleFactor 1 (cm per unit))");
    EXPECT_NEAR(sp["bbox_size_mm"][2].get<double>(), 193382.4, 0.5);

    CliResult obj = run_ov9d("info --json --unit m " + quoted(kData + "/meshes/fuze.obj"));
    ASSERT_EQ(obj.exit_code, 0) << obj.err;
    const json o = json::parse(obj.out)["objects"][0]["unit"];
    EXPECT_EQ(o["description"], "unit: m (--unit m)");
    EXPECT_TRUE(o["declared_mm_per_unit"].is_null());
    EXPECT_EQ(o["declared"], "OBJ declares none");
}

TEST(Cli, InfoExplicitUnitOverridesTheFilesWithAWarning) {
    const std::string box = kData + "/meshes/BoxTextured.glb";
    CliResult r = run_ov9d("info --unit mm " + quoted(box));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "warning: " + box +
                         ": --unit mm (1 mm/unit) contradicts the unit the file declares, m "
                         "(glTF: metres by specification); using 1 mm/unit\n");
    EXPECT_NE(r.out.find("1.0 × 1.0 × 1.0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("unit: mm (--unit mm; the file declares m: glTF: metres by "
                         "specification)"),
              std::string::npos)
        << r.out;
    // Agreeing is silent.
    CliResult m = run_ov9d("info --unit m " + quoted(box));
    ASSERT_EQ(m.exit_code, 0) << m.err;
    EXPECT_EQ(m.err, "");
    EXPECT_NE(m.out.find("unit: m (glTF: metres by specification; --unit m agrees)"),
              std::string::npos)
        << m.out;
}

// The example manifest gives every object a unit; Duck.glb's scale_to_mm 100 overrides its
// declared metres (1.65 m of duck) and says so.
TEST(Cli, InfoOnTheExampleManifestNamesEachObjectsUnit) {
    CliResult r = run_ov9d("info --json " + quoted(kExamples + "/objectset.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json objects = json::parse(r.out)["objects"];
    ASSERT_EQ(objects.size(), 4u);
    EXPECT_EQ(objects[0]["unit"]["description"], "unit: m (manifest unit)");
    EXPECT_EQ(objects[1]["unit"]["description"], "scale 15 mm/unit (manifest scale_to_mm)");
    EXPECT_EQ(objects[2]["unit"]["description"],
              "scale 100 mm/unit (manifest scale_to_mm; the file declares m: glTF: metres by "
              "specification)");
    EXPECT_NEAR(objects[2]["bbox_size_mm"][0].get<double>(), 165.48, 0.01);
    EXPECT_EQ(objects[3]["unit"]["description"], "scale 3 mm/unit (manifest scale_to_mm)");
    EXPECT_NE(r.err.find("duck_001/Duck.glb: manifest scale_to_mm (100 mm/unit) contradicts the "
                         "unit the file declares, m (glTF: metres by specification); using 100 "
                         "mm/unit\n"),
              std::string::npos)
        << r.err;
}

TEST(Cli, InfoOnABrokenMeshNamesTheFile) {
    std::string dir = make_temp_dir("cli_broken");
    write_text(dir + "/empty.obj", "");
    CliResult r = run_ov9d("info " + quoted(dir + "/empty.obj"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("error: " + dir + "/empty.obj: ", 0), 0u) << r.err;
}

TEST(Cli, InfoOnAManifestWithOneBrokenMeshReportsItAndTheRest) {
    std::string dir = make_temp_dir("cli_set");
    write_text(dir + "/bad/bad.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
    write_text(dir + "/good/good.obj", "v 0 0 0\nv 10 0 0\nv 0 20 0\nf 1 2 3\n");
    write_text(dir + "/objectset.json",
               R"({"objects": [{"name": "bad_001", "category": "bad", "mesh": "bad/bad.obj"},
                               {"name": "good_001", "category": "good", "mesh": "good/good.obj"}]})");
    CliResult r = run_ov9d("info --json " + quoted(dir + "/objectset.json"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("error: " + dir + "/bad/bad.obj"), std::string::npos) << r.err;
    json j = json::parse(r.out);
    ASSERT_EQ(j["objects"].size(), 1u);
    EXPECT_EQ(j["objects"][0]["name"], "good_001");
    EXPECT_NEAR(j["objects"][0]["bbox_size_mm"][1].get<double>(), 20.0, 1e-6);
    EXPECT_NEAR(j["objects"][0]["diameter_mm"].get<double>(), std::sqrt(500.0), 1e-4);
}

}  // namespace
}  // namespace ov9d::test

#include <filesystem>

#include "ov9d/io/bop_scene.h"

namespace ov9d::test {
namespace {

// A two-scene BOP dataset written with the io stage's writers.
TEST(Cli, InfoOnADatasetCountsScenesImagesAndObjects) {
    const std::string root = make_temp_dir("cli_dataset");
    ModelsInfo models;
    ObjectInfo a;
    a.obj_id = 1;
    a.bbox_min_mm = Vec3(-10, -20, -30);
    a.bbox_size_mm = Vec3(20, 40, 60);
    a.diameter_mm = 74.83;
    a.symmetries_continuous.push_back({Vec3::UnitZ(), Vec3::Zero()});
    ObjectInfo b = a;
    b.obj_id = 2;
    b.symmetries_continuous.clear();
    models[1] = a;
    models[2] = b;
    std::filesystem::create_directories(root + "/models");
    write_models_info(root + "/models/models_info.json", models);
    write_text(
        root + "/objects.json",
        R"({"1": {"name": "can_001", "category": "can"}, "2": {"name": "box_001", "category": "box"}})");
    for (const char* scene : {"can_001_000", "box_001_000"}) {
        const std::string dir = root + "/train/" + scene;
        std::filesystem::create_directories(dir);
        SceneGt gt;
        for (int im = 0; im < 3; ++im) {
            SceneGtInstance inst;
            inst.obj_id = scene[0] == 'c' ? 1 : 2;
            inst.cam_from_model.t = Vec3(0, 0, 500);
            gt[im] = {inst};
        }
        write_scene_gt(dir + "/scene_gt.json", gt);
    }
    CliResult r = run_ov9d("info --json " + quoted(root));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    json j = json::parse(r.out);
    EXPECT_EQ(j["images"], 6);
    EXPECT_EQ(j["instances"], 6);
    ASSERT_EQ(j["scenes"].size(), 2u);
    EXPECT_EQ(j["scenes"][0]["scene"], "box_001_000");  // sorted
    EXPECT_EQ(j["scenes"][0]["split"], "train");
    ASSERT_EQ(j["objects"].size(), 2u);
    EXPECT_EQ(j["objects"][0]["name"], "can_001");
    EXPECT_EQ(j["objects"][0]["symmetry"], "continuous");
    EXPECT_EQ(j["objects"][1]["symmetry"], "none");
    EXPECT_NEAR(j["objects"][0]["bbox_size_mm"][2].get<double>(), 60.0, 1e-12);

    CliResult t = run_ov9d("info " + quoted(root));
    ASSERT_EQ(t.exit_code, 0) << t.err;
    EXPECT_NE(t.out.find("2 scenes, 6 images, 6 instances, 2 objects"), std::string::npos) << t.out;
}

TEST(Cli, InfoOnABrokenDatasetFileNamesIt) {
    const std::string root = make_temp_dir("cli_bad_dataset");
    write_text(root + "/000001/scene_gt.json", "{\n  \"0\": [{\"cam_R_m2c\": [1, 0");
    CliResult r = run_ov9d("info " + quoted(root));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("error: " + root + "/000001/scene_gt.json: ", 0), 0u) << r.err;
}

}  // namespace
}  // namespace ov9d::test
