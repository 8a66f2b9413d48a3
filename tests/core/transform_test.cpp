#include "ov9d/core/transform.h"

#include <cmath>

#include <gtest/gtest.h>

namespace ov9d {
namespace {

TEST(Transform, ComposesDestinationFirst) {
    // world_from_model: rotate 90° about z, then move by (10, 0, 0).
    RigidTransform world_from_model{axis_angle(Vec3::UnitZ(), M_PI / 2), Vec3(10, 0, 0)};
    RigidTransform cam_from_world{Mat3::Identity(), Vec3(0, 0, 500)};
    RigidTransform cam_from_model = cam_from_world * world_from_model;
    Vec3 p_cam = cam_from_model * Vec3(1, 0, 0);
    // (1,0,0) → rotated to (0,1,0) → (10,1,0) in the world → (10,1,500) in the camera.
    EXPECT_NEAR(p_cam.x(), 10.0, 1e-12);
    EXPECT_NEAR(p_cam.y(), 1.0, 1e-12);
    EXPECT_NEAR(p_cam.z(), 500.0, 1e-12);
    Vec3 back = cam_from_model.inverse() * p_cam;
    EXPECT_NEAR((back - Vec3(1, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(Transform, SimilarityInverse) {
    SimilarityTransform cam_from_nocs{250.0, axis_angle(Vec3(1, 2, 3), 0.7), Vec3(5, -3, 900)};
    Vec3 p(0.1, -0.2, 0.3);
    Vec3 q = cam_from_nocs * p;
    EXPECT_NEAR((q - (250.0 * (cam_from_nocs.R * p) + Vec3(5, -3, 900))).norm(), 0, 1e-9);
    EXPECT_NEAR((cam_from_nocs.inverse() * q - p).norm(), 0, 1e-12);
    SimilarityTransform ident = cam_from_nocs * cam_from_nocs.inverse();
    EXPECT_NEAR(ident.s, 1.0, 1e-12);
    EXPECT_NEAR((ident.R - Mat3::Identity()).norm(), 0, 1e-12);
    EXPECT_NEAR(ident.t.norm(), 0, 1e-9);
}

TEST(Transform, RotationAngleIsAccurateNearZeroAndPi) {
    for (double angle : {0.0, 1e-7, 0.3, 1.0, M_PI / 2, M_PI - 1e-6, M_PI}) {
        Mat3 R = axis_angle(Vec3(0.3, -0.5, 0.8), angle);
        EXPECT_NEAR(rotation_angle(R), angle, 1e-9) << angle;
    }
}

TEST(Transform, IsRotationRejectsReflectionsAndScales) {
    EXPECT_TRUE(is_rotation(axis_angle(Vec3::UnitX(), 0.4)));
    Mat3 mirror = Mat3::Identity();
    mirror(2, 2) = -1;
    EXPECT_FALSE(is_rotation(mirror));
    EXPECT_FALSE(is_rotation(2.0 * Mat3::Identity()));
    Mat3 nan = Mat3::Identity();
    nan(0, 1) = std::nan("");
    EXPECT_FALSE(is_rotation(nan));
}

}  // namespace
}  // namespace ov9d
