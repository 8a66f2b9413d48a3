#include "ov9d/core/camera.h"

#include <gtest/gtest.h>

namespace ov9d {
namespace {

TEST(Camera, YcbvIntrinsics) {
    Camera cam = ycbv_camera();
    EXPECT_EQ(cam.width, 640);
    EXPECT_EQ(cam.height, 480);
    EXPECT_DOUBLE_EQ(cam.fx(), 1066.778);
    EXPECT_DOUBLE_EQ(cam.fy(), 1067.487);
    EXPECT_DOUBLE_EQ(cam.cx(), 312.9869);
    EXPECT_DOUBLE_EQ(cam.cy(), 241.3109);
}

TEST(Camera, ProjectionUsesPixelCentreConvention) {
    Camera cam = ycbv_camera();
    // A point on the optical axis lands at (cx, cy), inside pixel (312, 241).
    Vec2 uv = cam.project(Vec3(0, 0, 1000));
    EXPECT_DOUBLE_EQ(uv.x(), 312.9869);
    EXPECT_DOUBLE_EQ(uv.y(), 241.3109);
    // Back-projecting pixel (10, 20)'s centre at z = 800 and projecting returns (10.5, 20.5).
    Vec3 p = cam.back_project(Vec2(10.5, 20.5), 800.0);
    EXPECT_DOUBLE_EQ(p.z(), 800.0);
    Vec2 again = cam.project(p);
    EXPECT_NEAR(again.x(), 10.5, 1e-12);
    EXPECT_NEAR(again.y(), 20.5, 1e-12);
    // x = (u − cx)/fx · z.
    EXPECT_NEAR(p.x(), (10.5 - 312.9869) / 1066.778 * 800.0, 1e-12);
}

}  // namespace
}  // namespace ov9d
