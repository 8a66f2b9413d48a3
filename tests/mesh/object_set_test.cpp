#include "ov9d/mesh/object_set.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "mesh_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using test::LogCapture;
using test::TempDir;

const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(ObjectSet, Units) {
    EXPECT_EQ(unit_scale_to_mm("mm"), 1.0);
    EXPECT_EQ(unit_scale_to_mm("cm"), 10.0);
    EXPECT_EQ(unit_scale_to_mm("m"), 1000.0);
    try {
        unit_scale_to_mm("inch");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(e.reason().find("inch"), std::string::npos);
    }
}

TEST(ObjectSet, MeshFileExtensions) {
    EXPECT_TRUE(is_mesh_file("a/b/Scan.obj"));
    EXPECT_TRUE(is_mesh_file("x.GLB"));
    EXPECT_TRUE(is_mesh_file("x.STL"));
    EXPECT_FALSE(is_mesh_file("x.mtl"));
    EXPECT_FALSE(is_mesh_file("texture.jpg"));
    EXPECT_FALSE(is_mesh_file("objectset.json"));
}

TEST(ObjectSet, ReadsAManifest) {
    TempDir dir;
    dir.write("meshes/bottle_001/fuze.obj", kTriangleObj);
    dir.write("meshes/mug_002.ply", kTriangleObj);
    dir.write("scan.stl", kTriangleObj);
    const std::string manifest = dir.write("objectset.json", R"({"objects": [
        {"name": "bottle_001", "category": "bottle", "mesh": "meshes/bottle_001/fuze.obj",
         "unit": "m"},
        {"name": "mug_002", "mesh": "meshes/mug_002.ply", "unit": "cm"},
        {"name": "thing", "mesh": "./scan.stl", "scale_to_mm": 2.5}
    ]})");
    const ObjectSet set = read_object_set_manifest(manifest);
    EXPECT_EQ(set.source, manifest);
    ASSERT_EQ(set.objects.size(), 3u);
    const ObjectEntry& a = set.objects[0];
    EXPECT_EQ(a.name, "bottle_001");
    EXPECT_EQ(a.category, "bottle");
    EXPECT_EQ(a.mesh, "meshes/bottle_001/fuze.obj");
    EXPECT_EQ(a.scale_to_mm, 1000.0);
    EXPECT_EQ(a.scale_source, "manifest unit");
    EXPECT_TRUE(std::filesystem::equivalent(a.mesh_path, dir.file("meshes/bottle_001/fuze.obj")));
    EXPECT_EQ(set.objects[1].category, "mug");  // the name up to its last '_'
    EXPECT_EQ(set.objects[1].scale_to_mm, 10.0);
    EXPECT_EQ(set.objects[2].category, "thing");
    EXPECT_EQ(set.objects[2].scale_to_mm, 2.5);
    EXPECT_EQ(set.objects[2].scale_source, "manifest scale_to_mm");
    EXPECT_EQ(set.objects[2].unit_request().mm_per_unit, 2.5);
    EXPECT_TRUE(std::filesystem::equivalent(set.objects[2].mesh_path, dir.file("scan.stl")));
}

// Without unit or scale_to_mm the entry gives none: the file's declared unit applies, or mm.
TEST(ObjectSet, WithoutAUnitTheFileDecides) {
    TempDir dir;
    dir.write("a.obj", kTriangleObj);
    const ObjectSet set = read_object_set_manifest(
        dir.write("set.json", R"({"objects": [{"name": "a_1", "mesh": "a.obj"}]})"));
    ASSERT_EQ(set.objects.size(), 1u);
    EXPECT_FALSE(set.objects[0].scale_to_mm.has_value());
    EXPECT_FALSE(set.objects[0].unit_request().mm_per_unit.has_value());
}

// Each bad manifest must fail naming the manifest and the offending thing.
void expect_manifest_error(const TempDir& dir, const std::string& json,
                           const std::vector<std::string>& parts) {
    const std::string manifest = dir.write("objectset.json", json);
    try {
        read_object_set_manifest(manifest);
        ADD_FAILURE() << "accepted: " << json;
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), manifest);
        for (const std::string& part : parts)
            EXPECT_NE(e.reason().find(part), std::string::npos)
                << "reason: " << e.reason() << "\nexpected to contain: " << part;
    }
}

TEST(ObjectSet, ManifestErrors) {
    TempDir dir;
    dir.write("a.obj", kTriangleObj);
    dir.write("inner/b.obj", kTriangleObj);
    dir.write("notes.txt", "hello");
    TempDir outside;
    outside.write("secret.obj", kTriangleObj);

    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "a.obj"}], "colour": 1})",
                          {"unknown key 'colour'"});
    // A misspelt required key: the error says which key it probably is.
    expect_manifest_error(dir, R"({"object": [{"name": "a_1", "mesh": "a.obj"}]})",
                          {"missing \"objects\"", "'object'"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "a.obj", "colour": 1}]})",
                          {"objects[0]", "colour"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "a.obj"},
                                               {"name": "a_1", "mesh": "inner/b.obj"}]})",
                          {"objects[1]", "duplicate", "a_1"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "missing.obj"}]})",
                          {"missing.obj", "not found"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "../x/secret.obj"}]})",
                          {"../x/secret.obj", "leaves"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "inner/../../a.obj"}]})",
                          {"inner/../../a.obj", "leaves"});
    expect_manifest_error(
        dir, R"({"objects": [{"name": "a_1", "mesh": ")" + outside.file("secret.obj") + R"("}]})",
        {"absolute"});
    expect_manifest_error(dir, R"({"objects": [{"mesh": "a.obj"}]})", {"objects[0]", "name"});
    expect_manifest_error(dir, R"({"objects": [{"name": "", "mesh": "a.obj"}]})", {"name"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a/b", "mesh": "a.obj"}]})", {"a/b"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1"}]})", {"a_1", "mesh"});
    expect_manifest_error(dir, R"({"objects": [{"name": 7, "mesh": "a.obj"}]})",
                          {"name", "string"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "a.obj", "unit": "ft"}]})",
                          {"a_1", "ft"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "a.obj", "unit": "m",
                                                "scale_to_mm": 1000}]})",
                          {"not both"});
    expect_manifest_error(dir,
                          R"({"objects": [{"name": "a_1", "mesh": "a.obj", "scale_to_mm": -3}]})",
                          {"scale_to_mm", "-3"});
    expect_manifest_error(dir,
                          R"({"objects": [{"name": "a_1", "mesh": "a.obj", "scale_to_mm": 0}]})",
                          {"scale_to_mm"});
    expect_manifest_error(dir,
                          R"({"objects": [{"name": "a_1", "mesh": "a.obj", "scale_to_mm": "10"}]})",
                          {"scale_to_mm", "number"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "notes.txt"}]})",
                          {"notes.txt", "format"});
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "inner"}]})",
                          {"inner", "not a file"});
    expect_manifest_error(dir, R"({"objects": []})", {"empty"});
    expect_manifest_error(dir, R"({"objects": {"name": "a"}})", {"objects", "array"});
    expect_manifest_error(dir, R"({})", {"objects"});
    expect_manifest_error(dir, R"([1, 2])", {"object"});
    expect_manifest_error(dir, "{\"objects\": [\n  {\"name\": \"a_1\",, }]}", {"line 2"});
    expect_manifest_error(dir, R"({"objects": ["a.obj"]})", {"objects[0]", "object"});
}

TEST(ObjectSet, SymlinkOutOfTheFolderIsRejected) {
    TempDir dir, outside;
    outside.write("secret.obj", kTriangleObj);
    std::filesystem::create_directory_symlink(outside.path(),
                                              std::filesystem::path(dir.path()) / "link");
    expect_manifest_error(dir, R"({"objects": [{"name": "a_1", "mesh": "link/secret.obj"}]})",
                          {"link/secret.obj", "leaves"});
    // A link that stays inside is fine.
    dir.write("real/c.obj", kTriangleObj);
    std::filesystem::create_directory_symlink(std::filesystem::path(dir.path()) / "real",
                                              std::filesystem::path(dir.path()) / "alias");
    const ObjectSet set = read_object_set_manifest(
        dir.write("objectset.json", R"({"objects": [{"name": "c_1", "mesh": "alias/c.obj"}]})"));
    EXPECT_EQ(set.objects.size(), 1u);
}

TEST(ObjectSet, MissingManifestFile) {
    TempDir dir;
    EXPECT_THROW(read_object_set_manifest(dir.file("objectset.json")), Error);
    EXPECT_THROW(open_object_set(dir.file("nowhere")), Error);
}

// <root>/<category>/<object>/... like OmniObject3D's raw_scans.
void make_tree(const TempDir& dir) {
    dir.write("root/bottle/bottle_002/Scan/Scan.obj", kTriangleObj);
    dir.write("root/bottle/bottle_002/Scan/Scan.mtl", "");
    dir.write("root/bottle/bottle_002/Scan/Scan.jpg", "");
    dir.write("root/bottle/bottle_002/model.glb", "glb");  // Scan/Scan.obj wins
    dir.write("root/bottle/bottle_001/render/a/b/deep.obj", kTriangleObj);
    dir.write("root/bottle/bottle_001/mesh.glb", "glb");  // obj beats glb, however deep
    dir.write("root/bottle/bottle_001/notes.txt", "");
    dir.write("root/mug/mug_001/z.ply", kTriangleObj);
    dir.write("root/mug/mug_001/a.stl", kTriangleObj);    // ply beats stl
    dir.write("root/mug/mug_001/x/y.ply", kTriangleObj);  // shorter path wins among plys
    dir.write("root/mug/mug_003/images/photo.jpg", "");   // no mesh: skipped with a warning
    dir.write("root/apple/apple_001/b.obj", kTriangleObj);
    dir.write("root/apple/apple_001/a.obj", kTriangleObj);  // same rank: name order
    dir.write("root/README.txt", "");                       // files at the top are ignored
}

TEST(ObjectSet, DiscoversAnOmniObject3DTree) {
    TempDir dir;
    make_tree(dir);
    LogCapture log;
    const ObjectSet set = discover_object_tree(dir.file("root"), {10.0, "--unit cm"});
    ASSERT_EQ(set.objects.size(), 4u);
    const std::vector<std::pair<std::string, std::string>> expected = {{"apple", "apple_001"},
                                                                       {"bottle", "bottle_001"},
                                                                       {"bottle", "bottle_002"},
                                                                       {"mug", "mug_001"}};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(set.objects[i].category, expected[i].first);
        EXPECT_EQ(set.objects[i].name, expected[i].second);
        EXPECT_EQ(set.objects[i].scale_to_mm, 10.0);
        EXPECT_EQ(set.objects[i].scale_source, "--unit cm");
        EXPECT_TRUE(std::filesystem::is_regular_file(set.objects[i].mesh_path));
    }
    EXPECT_EQ(set.objects[0].mesh, "apple/apple_001/a.obj");
    EXPECT_EQ(set.objects[1].mesh, "bottle/bottle_001/render/a/b/deep.obj");
    EXPECT_EQ(set.objects[2].mesh, "bottle/bottle_002/Scan/Scan.obj");
    EXPECT_EQ(set.objects[3].mesh, "mug/mug_001/z.ply");
    EXPECT_TRUE(std::filesystem::equivalent(set.objects[2].mesh_path,
                                            dir.file("root/bottle/bottle_002/Scan/Scan.obj")));
    EXPECT_TRUE(log.contains("mug_003")) << log.joined();
}

TEST(ObjectSet, TreeWithoutMeshesIsAnError) {
    TempDir dir;
    dir.write("root/bottle/bottle_001/photo.jpg", "");
    LogCapture log;
    try {
        discover_object_tree(dir.file("root"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir.file("root"));
        EXPECT_NE(e.reason().find("no mesh"), std::string::npos);
    }
    std::filesystem::create_directories(dir.file("empty"));
    EXPECT_THROW(discover_object_tree(dir.file("empty")), Error);
    EXPECT_THROW(discover_object_tree(dir.write("file.obj", kTriangleObj)), Error);
    EXPECT_THROW(discover_object_tree(dir.file("root"), {-1.0, "--scale-to-mm"}), Error);
}

TEST(ObjectSet, DuplicateNamesAcrossCategoriesAreAnError) {
    TempDir dir;
    dir.write("root/a/thing_1/m.obj", kTriangleObj);
    dir.write("root/b/thing_1/m.obj", kTriangleObj);
    try {
        discover_object_tree(dir.file("root"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(e.reason().find("thing_1"), std::string::npos);
    }
}

TEST(ObjectSet, OpenPicksManifestOrDiscovery) {
    TempDir dir;
    make_tree(dir);
    LogCapture log;  // mug_003 has no mesh
    // A folder without objectset.json: discovery.
    const ObjectSet discovered = open_object_set(dir.file("root"));
    EXPECT_EQ(discovered.objects.size(), 4u);
    EXPECT_FALSE(discovered.objects[0].scale_to_mm.has_value());
    // A folder with one: the manifest, even though discovery would find more.
    dir.write("root/objectset.json",
              R"({"objects": [{"name": "only", "mesh": "mug/mug_001/a.stl", "unit": "cm"}]})");
    const ObjectSet from_folder = open_object_set(dir.file("root"));
    ASSERT_EQ(from_folder.objects.size(), 1u);
    EXPECT_EQ(from_folder.objects[0].name, "only");
    EXPECT_EQ(from_folder.objects[0].scale_to_mm, 10.0);
    // The manifest file itself.
    EXPECT_EQ(open_object_set(dir.file("root/objectset.json")).objects[0].name, "only");
}

}  // namespace
}  // namespace ov9d

namespace ov9d::test {
namespace {

// One rule for object sets and `render frame`: only a trailing _<digits> is a number.
TEST(ObjectSet, CategoryIsTheNameWithoutItsTrailingNumber) {
    EXPECT_EQ(category_of_object_name("bottle_001"), "bottle");
    EXPECT_EQ(category_of_object_name("toy_truck_012"), "toy_truck");
    EXPECT_EQ(category_of_object_name("thing_1"), "thing");
    EXPECT_EQ(category_of_object_name("coffee_mug"), "coffee_mug");
    EXPECT_EQ(category_of_object_name("mug"), "mug");
    EXPECT_EQ(category_of_object_name("_001"), "_001");
    EXPECT_EQ(category_of_object_name("cup_"), "cup_");
    EXPECT_EQ(category_of_object_name("cup_01a"), "cup_01a");
    // A manifest entry without a category gets the same.
    TempDir dir;
    dir.write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const ObjectSet set = read_object_set_manifest(
        dir.write("set.json", R"({"objects": [{"name": "coffee_mug", "mesh": "a.obj"},
                                    {"name": "toy_truck_012", "mesh": "a.obj"}]})"));
    EXPECT_EQ(set.objects[0].category, "coffee_mug");
    EXPECT_EQ(set.objects[1].category, "toy_truck");
}

}  // namespace
}  // namespace ov9d::test
