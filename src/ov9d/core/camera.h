// A pinhole camera: intrinsics K, image size, and where it stands in the world.
#pragma once

#include "ov9d/core/transform.h"

namespace ov9d {

struct Camera {
    Mat3 K = Mat3::Identity();  // [fx 0 cx; 0 fy cy; 0 0 1], pixels
    int width = 0;
    int height = 0;
    RigidTransform cam_from_world;

    double fx() const { return K(0, 0); }
    double fy() const { return K(1, 1); }
    double cx() const { return K(0, 2); }
    double cy() const { return K(1, 2); }

    // Continuous pixel coordinates of a camera-frame point: pixel (u, v) covers [u, u+1) ×
    // [v, v+1), so its centre is (u + 0.5, v + 0.5).
    Vec2 project(const Vec3& p_cam) const {
        return {fx() * p_cam.x() / p_cam.z() + cx(), fy() * p_cam.y() / p_cam.z() + cy()};
    }
    // The camera-frame point at depth z (mm, along the optical axis) behind pixel position uv.
    Vec3 back_project(const Vec2& uv, double z) const {
        return {(uv.x() - cx()) / fx() * z, (uv.y() - cy()) / fy() * z, z};
    }
};

// The camera-frame point at depth z_mm (along the optical axis) behind the centre of pixel
// (u, v), for intrinsics K: the back-projection every reader of depth images shares.
inline Vec3 back_project_pixel_centre(const Mat3& K, int u, int v, double z_mm) {
    return {(u + 0.5 - K(0, 2)) / K(0, 0) * z_mm, (v + 0.5 - K(1, 2)) / K(1, 1) * z_mm, z_mm};
}

// YCB-V's intrinsics (BOP), the default of OO3D-9D's renders: 640×480.
Camera ycbv_camera();

}  // namespace ov9d
