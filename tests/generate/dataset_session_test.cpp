// The dataset session every generator writes through: which folders it claims and which it
// refuses (naming what differs), how a forced claim drops the old records, how an object whose
// record changed is refused or forgotten, and how a frame's depth_scale is chosen and recorded.
#include "ov9d/generate/dataset_session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error_text.h"
#include "common/temp_dir.h"
#include "ov9d/core/error.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_scene.h"

namespace ov9d {
namespace {

using test::error_of;

namespace fs = std::filesystem;
using test::TempDir;

Json identity(double spp) {
    return {{"command", "render single"}, {"recipe", {{"spp", spp}, {"seed", 0}}}};
}

DatasetLayout layout_at(const std::string& root) {
    DatasetLayout layout;
    layout.root = root;
    layout.rgb_ext = ".png";
    return layout;
}

// A 3×2 frame with one object: its depth (mm) given, everything else small and valid.
FrameImages tiny_frame(const std::vector<float>& depth_mm) {
    FrameImages f;
    f.width = 3;
    f.height = 2;
    f.rgb8 = {3, 2, 3, std::vector<std::uint8_t>(18, 100)};
    f.depth_mm = depth_mm;
    f.nocs.width = 3;
    f.nocs.height = 2;
    f.nocs.nocs.assign(6, Eigen::Vector3f(0.5f, 0.5f, 0.5f));
    f.nocs.visible.assign(6, 1);
    ObjectImages object;
    object.mask = {3, 2, 1, std::vector<std::uint8_t>(6, 255)};
    object.mask_visib = object.mask;
    object.gt_info.px_count_all = object.gt_info.px_count_visib = 6;
    object.gt_info.px_count_valid = 6;
    object.gt_info.visib_fract = 1;
    object.gt_info.bbox_obj = object.gt_info.bbox_visib = {0, 0, 2, 1};
    f.objects.push_back(object);
    return f;
}

// The camera of tiny_frame's images (K does not matter to the session).
Camera tiny_camera() {
    Camera camera = ycbv_camera();
    camera.width = 3;
    camera.height = 2;
    return camera;
}

ObjectInfo cube_info() {
    ObjectInfo info;
    info.obj_id = 1;
    info.bbox_size_mm = Vec3(10, 10, 10);
    info.bbox_min_mm = Vec3(-5, -5, -5);
    return info;
}

TEST(DatasetSession, ClaimsNewEmptyAndOwnFoldersAndRefusesOthers) {
    TempDir dir;
    const std::string root = dir.file("ds");
    { DatasetSession s(layout_at(root), identity(64), false); }
    EXPECT_TRUE(fs::exists(root + "/.ov9d/run.json"));
    { DatasetSession again(layout_at(root), identity(64), false); }  // the same run resumes

    // Another recipe: refused, naming the key that differs.
    EXPECT_EQ(error_of([&] { DatasetSession(layout_at(root), identity(16), false); }),
              root +
                  ": was rendered with a recipe that differs in: spp; choose another --out, "
                  "or pass --force to render every frame again");
    // Another command.
    EXPECT_NE(error_of([&] {
                  DatasetSession(layout_at(root), Json{{"command", "render frame"}}, false);
              }).find("was rendered with `render single`"),
              std::string::npos);
    // A folder ov9d did not make; check() refuses it without writing anything.
    const std::string theirs = dir.write("theirs/notes.txt", "mine");
    const std::string theirs_root = fs::path(theirs).parent_path().string();
    EXPECT_EQ(error_of([&] { DatasetSession::check(layout_at(theirs_root), identity(64), false); }),
              theirs_root +
                  ": is not empty and is not an ov9d render single output; choose "
                  "another --out or pass --force");
    EXPECT_FALSE(fs::exists(theirs_root + "/.ov9d"));
    EXPECT_EQ(error_of([&] { DatasetSession::check(layout_at(theirs), identity(64), false); }),
              theirs + ": exists and is not a folder");
}

TEST(DatasetSession, ForcedClaimDropsTheRecordsOfTheOtherRun) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.file("ds"));
    const FrameId frame{"train", "obj_000", 0};
    const Camera camera = tiny_camera();
    const ObjectInfo info = cube_info();
    {
        DatasetSession s(layout, identity(64), false);
        s.write_frame(frame, tiny_frame(std::vector<float>(6, 500.0f)), camera, 0.1,
                      {{&info, RigidTransform{}}});
        EXPECT_TRUE(s.frame_done(frame));
    }
    DatasetSession forced(layout, identity(16), true);
    EXPECT_FALSE(forced.frame_done(frame));
    EXPECT_FALSE(fs::exists(layout.state_dir() + "/frames"));
}

TEST(DatasetSession, DepthScaleGrowsOnlyWhenTheFarthestDepthWouldClamp) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.file("ds"));
    DatasetSession s(layout, identity(64), false);
    const Camera camera = tiny_camera();
    const ObjectInfo info = cube_info();
    // 6553.5 mm is the last depth 0.1 holds; 24,700 mm (a 5 m truck at 5 diagonals) needs 0.5.
    const std::vector<float> near = {0, 500, 6553.4f, 1000, 1000, 1000};
    const std::vector<float> far = {0, 500, 24700, 1000, 1000, 1000};
    s.write_frame({"train", "s", 0}, tiny_frame(near), camera, 0.1, {{&info, RigidTransform{}}});
    s.write_frame({"train", "s", 1}, tiny_frame(far), camera, 0.1, {{&info, RigidTransform{}}});
    s.write_scene("train", "s");
    const SceneCameras cameras =
        read_scene_camera(layout.scene_file("train", "s", "scene_camera.json"));
    EXPECT_EQ(cameras.at(0).depth_scale, 0.1);
    EXPECT_EQ(cameras.at(1).depth_scale, 0.5);
    const DepthImage png = read_depth_png(layout.depth_path("train", "s", 1));
    EXPECT_EQ(png.pixels[2], 49400);  // 24,700 mm / 0.5, not clamped at 65535
    EXPECT_EQ(png.pixels[1], 1000);
}

TEST(DatasetSession, AChangedObjectIsRefusedUnlessForcedAndThenItsFramesAreForgotten) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.file("ds"));
    Model model;
    model.mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    model.mesh.triangles = {{0, 1, 2}};
    model.mesh.materials.resize(1);
    model.mesh.triangle_materials = {0};
    model.info.obj_id = 1;
    model.info.bbox_min_mm = Vec3(-1, -1, 0);
    model.info.bbox_size_mm = Vec3(2, 2, 0);
    const Json bottle = {{"name", "bottle_001"}}, can = {{"name", "can_001"}};
    const Camera camera = tiny_camera();
    const FrameId frame{"train", "bottle_001_000", 0};
    {
        DatasetSession s(layout, identity(64), false);
        s.register_object(model, bottle, "train", {"bottle_001_000"});
        s.write_frame(frame, tiny_frame(std::vector<float>(6, 500.0f)), camera, 0.1,
                      {{&model.info, RigidTransform{}}});
        s.register_object(model, bottle, "train", {"bottle_001_000"});  // the same: fine
        EXPECT_EQ(s.recorded_object(1), bottle);
        const std::string message =
            error_of([&] { s.register_object(model, can, "train", {"bottle_001_000"}); });
        EXPECT_NE(message.find("object 1 was rendered as {\"name\":\"bottle_001\"}, now it is "
                               "{\"name\":\"can_001\"}"),
                  std::string::npos)
            << message;
        EXPECT_TRUE(s.frame_done(frame));
    }
    DatasetSession forced(layout, identity(64), true);
    forced.register_object(model, can, "train", {"bottle_001_000"});
    EXPECT_FALSE(forced.frame_done(frame));
    EXPECT_EQ(forced.recorded_object(1), can);
}

}  // namespace
}  // namespace ov9d
