#include "ov9d/io/dataset.h"

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using io_test::put_file;
using io_test::TempDir;

const char* const kInstance =
    R"({"cam_R_m2c": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], "cam_t_m2c": [0.0, 0.0, 500.0], "obj_id": 1})";

// scene_gt.json with `images` images of `per_image` instances each.
std::string scene_gt(int images, int per_image) {
    std::string text = "{\n";
    for (int im = 0; im < images; ++im) {
        text += "  \"" + std::to_string(im) + "\": [";
        for (int k = 0; k < per_image; ++k) text += std::string(k ? ", " : "") + kInstance;
        text += im + 1 < images ? "],\n" : "]\n";
    }
    return text + "}";
}

const char* const kCameraEntry =
    R"({"cam_K": [500.0, 0.0, 320.0, 0.0, 500.0, 240.0, 0.0, 0.0, 1.0], "depth_scale": 0.1})";

TEST(Dataset, ScansSplitsAndScenesInOrder) {
    TempDir dir;
    const std::string root = dir / "ds";
    put_file(root + "/camera.json", "{}");
    put_file(
        root + "/models/models_info.json",
        R"({"10": {"diameter": 1, "min_x": 0, "min_y": 0, "min_z": 0, "size_x": 1, "size_y": 1, "size_z": 1},)"
        R"( "2": {"diameter": 1, "min_x": 0, "min_y": 0, "min_z": 0, "size_x": 1, "size_y": 1, "size_z": 1}})");
    put_file(root + "/train_pbr/000010/scene_gt.json", scene_gt(3, 2));
    put_file(root + "/train_pbr/000002/scene_gt.json", scene_gt(2, 1));
    put_file(root + "/train_pbr/000002/scene_camera.json", "this is not read when scene_gt exists");
    put_file(root + "/test/000001/scene_camera.json",
             std::string("{\"0\": ") + kCameraEntry + ", \"5\": " + kCameraEntry + "}");
    put_file(root + "/test/notes/readme.txt", "not a scene");
    put_file(root + "/train_pbr/.000003.tmp/scene_gt.json", scene_gt(9, 9));  // hidden: skipped

    EXPECT_TRUE(is_bop_dataset(root));
    const DatasetSummary s = scan_dataset(root);
    EXPECT_EQ(s.root, root);
    ASSERT_EQ(s.scenes.size(), 3u);
    EXPECT_EQ(s.scenes[0].split, "test");
    EXPECT_EQ(s.scenes[0].name, "000001");
    EXPECT_EQ(s.scenes[0].path, root + "/test/000001");
    EXPECT_EQ(s.scenes[0].images, 2);
    EXPECT_EQ(s.scenes[0].instances, 0);
    EXPECT_EQ(s.scenes[1].split, "train_pbr");
    EXPECT_EQ(s.scenes[1].name, "000002");
    EXPECT_EQ(s.scenes[1].images, 2);
    EXPECT_EQ(s.scenes[1].instances, 2);
    EXPECT_EQ(s.scenes[2].name, "000010");
    EXPECT_EQ(s.scenes[2].images, 3);
    EXPECT_EQ(s.scenes[2].instances, 6);
    EXPECT_EQ(s.images, 7);
    EXPECT_EQ(s.instances, 8);
    EXPECT_EQ(s.obj_ids, (std::vector<int>{2, 10}));
}

TEST(Dataset, ScenesAtTheRoot) {
    TempDir dir;
    put_file(dir / "bottle_001_000/scene_gt.json", scene_gt(4, 1));
    put_file(dir / "apple_002_000/scene_gt.json", scene_gt(1, 3));
    const DatasetSummary s = scan_dataset(dir.path());
    ASSERT_EQ(s.scenes.size(), 2u);
    EXPECT_EQ(s.scenes[0].split, "");
    EXPECT_EQ(s.scenes[0].name, "apple_002_000");
    EXPECT_EQ(s.scenes[0].path, dir / "apple_002_000");
    EXPECT_EQ(s.scenes[1].name, "bottle_001_000");
    EXPECT_EQ(s.images, 5);
    EXPECT_EQ(s.instances, 7);
    EXPECT_TRUE(s.obj_ids.empty());
}

TEST(Dataset, NotADatasetAndBrokenScenes) {
    TempDir dir;
    EXPECT_FALSE(is_bop_dataset(dir.path()));
    EXPECT_FALSE(is_bop_dataset(dir / "missing"));
    put_file(dir / "a/b/c/scene_gt.json", scene_gt(1, 1));  // depth 3: too deep
    EXPECT_FALSE(is_bop_dataset(dir.path()));
    EXPECT_THROW(scan_dataset(dir.path()), Error);
    try {
        scan_dataset(dir / "missing");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "missing");
        EXPECT_EQ(e.reason(), "does not exist");
    }

    put_file(dir / "x/000000/scene_gt.json", "{\"0\": [");
    EXPECT_TRUE(is_bop_dataset(dir.path()));
    try {
        scan_dataset(dir.path());
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "x/000000/scene_gt.json");
    }
}

}  // namespace
}  // namespace ov9d
