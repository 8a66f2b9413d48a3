// The look-at camera: the target lands on the principal point, up is up in the image, and the
// result is a rotation, also for views along the up axis.
#include "ov9d/scene/look_at.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ov9d/core/camera.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

struct View {
    Vec3 eye, target, up;
};

// A mix of general poses, axis-aligned ones and up vectors of any length.
const View kViews[] = {
    {{0, 0, -1000}, {0, 0, 0}, {0, 1, 0}},
    {{300, 200, 900}, {10, -20, 5}, {0, 1, 0}},
    {{-700, 50, 120}, {0, 0, 0}, {0, 0, 3}},
    {{0.3, -2000, 1}, {0, 0, 0}, {1, 1, 0}},
    {{123, 456, -789}, {-50, 60, 70}, {0.2, -0.9, 0.1}},
};

TEST(LookAt, TargetProjectsToThePrincipalPoint) {
    const Camera cam0 = ycbv_camera();
    for (const View& v : kViews) {
        const RigidTransform cam_from_world = cam_from_world_look_at(v.eye, v.target, v.up);
        const Vec3 p_cam = cam_from_world * v.target;
        EXPECT_NEAR(p_cam.z(), (v.target - v.eye).norm(), 1e-9);
        const Vec2 uv = cam0.project(p_cam);
        EXPECT_NEAR(uv.x(), cam0.cx(), 1e-9);
        EXPECT_NEAR(uv.y(), cam0.cy(), 1e-9);
        // The eye is the camera centre.
        EXPECT_NEAR((cam_from_world * v.eye).norm(), 0, 1e-9);
    }
}

TEST(LookAt, UpIsUpInTheImageAndRightIsRight) {
    const Camera cam = ycbv_camera();
    for (const View& v : kViews) {
        const RigidTransform cam_from_world = cam_from_world_look_at(v.eye, v.target, v.up);
        const double step = 0.05 * (v.target - v.eye).norm();
        const Vec2 above = cam.project(cam_from_world * (v.target + step * v.up.normalized()));
        EXPECT_LT(above.y(), cam.cy() - 1.0);
        // The camera's y axis (down in the image) points against up: no roll beyond that.
        const Vec3 view = (v.target - v.eye).normalized();
        const Vec3 up_ortho = (v.up - v.up.dot(view) * view).normalized();
        EXPECT_NEAR(cam_from_world.R.row(1).dot(-up_ortho), 1.0, 1e-12);
        // x right: the camera's x axis is view × up.
        EXPECT_NEAR(cam_from_world.R.row(0).dot(view.cross(up_ortho)), 1.0, 1e-12);
    }
}

TEST(LookAt, ResultIsARotation) {
    for (const View& v : kViews)
        EXPECT_TRUE(is_rotation(cam_from_world_look_at(v.eye, v.target, v.up).R, 1e-12));
}

TEST(LookAt, UpAlongTheViewPicksAnotherUpDeterministically) {
    const Vec3 up(0, 1, 0);
    for (double sign : {1.0, -1.0}) {
        // Straight down (or up) the up axis, exactly and within rounding.
        for (const Vec3& eye : {Vec3(0, sign * 800, 0), Vec3(1e-13, sign * 800, 0)}) {
            const RigidTransform a = cam_from_world_look_at(eye, Vec3::Zero(), up);
            const RigidTransform b = cam_from_world_look_at(eye, Vec3::Zero(), up);
            ASSERT_TRUE(a.R.allFinite());
            EXPECT_TRUE(is_rotation(a.R, 1e-12));
            EXPECT_EQ(a.R, b.R);
            const Vec2 uv = ycbv_camera().project(a * Vec3::Zero());
            EXPECT_NEAR(uv.x(), ycbv_camera().cx(), 1e-9);
            EXPECT_NEAR(uv.y(), ycbv_camera().cy(), 1e-9);
        }
    }
}

TEST(LookAt, DegenerateInputIsAnError) {
    EXPECT_THROW(cam_from_world_look_at(Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3::UnitY()), Error);
    EXPECT_THROW(cam_from_world_look_at(Vec3(0, 0, -5), Vec3::Zero(), Vec3::Zero()), Error);
    EXPECT_THROW(cam_from_world_look_at(Vec3(NAN, 0, -5), Vec3::Zero(), Vec3::UnitY()), Error);
}

TEST(AzimuthElevation, AxesAndAnglesForYUp) {
    const Vec3 up = Vec3::UnitY();
    EXPECT_NEAR((direction_from_azimuth_elevation(0, 0, up) - Vec3::UnitX()).norm(), 0, 1e-12);
    EXPECT_NEAR((direction_from_azimuth_elevation(90, 0, up) + Vec3::UnitZ()).norm(), 0, 1e-12);
    EXPECT_NEAR((direction_from_azimuth_elevation(17, 90, up) - up).norm(), 0, 1e-12);
    EXPECT_NEAR((direction_from_azimuth_elevation(17, -90, up) + up).norm(), 0, 1e-12);
    for (double az : {-170.0, 0.0, 30.0, 200.0})
        for (double el : {-60.0, 0.0, 25.0, 80.0}) {
            const Vec3 d = direction_from_azimuth_elevation(az, el, 2.5 * up);
            EXPECT_NEAR(d.norm(), 1.0, 1e-12);
            EXPECT_NEAR(std::asin(d.dot(up)) * 180 / M_PI, el, 1e-9);
            // Counter-clockwise seen from +y: from +x towards −z.
            EXPECT_NEAR(std::atan2(-d.z(), d.x()) * 180 / M_PI,
                        std::remainder(az, 360.0) * (std::abs(el) < 90 ? 1 : 0), 1e-9);
        }
}

TEST(AzimuthElevation, AnyUpGivesTheElevationAboutIt) {
    const Vec3 up = Vec3(1, -2, 0.5).normalized();
    for (double el : {-45.0, 10.0, 70.0}) {
        const Vec3 d = direction_from_azimuth_elevation(123, el, up);
        EXPECT_NEAR(std::asin(d.dot(up)) * 180 / M_PI, el, 1e-9);
    }
    EXPECT_THROW(direction_from_azimuth_elevation(0, 0, Vec3::Zero()), Error);
    EXPECT_THROW(direction_from_azimuth_elevation(NAN, 0, Vec3::UnitY()), Error);
}

}  // namespace
}  // namespace ov9d
