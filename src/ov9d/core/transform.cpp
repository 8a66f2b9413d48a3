#include "ov9d/core/transform.h"

#include <algorithm>
#include <cmath>

namespace ov9d {

double rotation_angle(const Mat3& R) {
    // acos of the trace is ill-conditioned near 0 and π; atan2 of sin and cos is not.
    Vec3 axis_sin(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
    double sin_angle = 0.5 * axis_sin.norm();
    double cos_angle = 0.5 * (R.trace() - 1.0);
    return std::atan2(sin_angle, std::clamp(cos_angle, -1.0, 1.0));
}

Mat3 axis_angle(const Vec3& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

bool is_rotation(const Mat3& R, double tol) {
    if (!R.allFinite()) return false;
    return (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() <= tol &&
           std::abs(R.determinant() - 1.0) <= tol;
}

bool is_finite(const RigidTransform& T) {
    return T.R.allFinite() && T.t.allFinite();
}

}  // namespace ov9d
