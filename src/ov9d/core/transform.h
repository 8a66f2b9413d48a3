// Rigid and similarity transforms. A transform is named for the frames it maps between,
// destination first (`cam_from_model`), so compositions read right to left:
// cam_from_model = cam_from_world * world_from_model.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ov9d {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

// p_dst = R * p_src + t, with R a rotation.
struct RigidTransform {
    Mat3 R = Mat3::Identity();
    Vec3 t = Vec3::Zero();

    static RigidTransform identity() { return {}; }
    static RigidTransform from_matrix(const Mat4& m) {
        return {m.topLeftCorner<3, 3>(), m.topRightCorner<3, 1>()};
    }

    Vec3 operator*(const Vec3& p) const { return R * p + t; }
    RigidTransform operator*(const RigidTransform& b) const { return {R * b.R, R * b.t + t}; }
    RigidTransform inverse() const { return {R.transpose(), -(R.transpose() * t)}; }
    Vec3 rotate(const Vec3& v) const { return R * v; }
    Mat4 matrix() const {
        Mat4 m = Mat4::Identity();
        m.topLeftCorner<3, 3>() = R;
        m.topRightCorner<3, 1>() = t;
        return m;
    }
};

// p_dst = s * R * p_src + t: what Umeyama's method recovers from NOCS ↔ camera points.
struct SimilarityTransform {
    double s = 1.0;
    Mat3 R = Mat3::Identity();
    Vec3 t = Vec3::Zero();

    Vec3 operator*(const Vec3& p) const { return s * (R * p) + t; }
    SimilarityTransform operator*(const SimilarityTransform& b) const {
        return {s * b.s, R * b.R, s * (R * b.t) + t};
    }
    SimilarityTransform inverse() const {
        Mat3 Rt = R.transpose();
        return {1.0 / s, Rt, -(Rt * t) / s};
    }
    RigidTransform rigid() const { return {R, t}; }
};

// Angle of a rotation matrix, in radians, in [0, π]; robust near 0 and π.
double rotation_angle(const Mat3& R);

// Rotation by `angle` radians about `axis` (need not be unit length; must be non-zero).
Mat3 axis_angle(const Vec3& axis, double angle);

// True if R is a rotation: RᵀR = I and det R = +1 within `tol`.
bool is_rotation(const Mat3& R, double tol = 1e-6);

// True if every entry is finite.
bool is_finite(const RigidTransform& T);

}  // namespace ov9d
