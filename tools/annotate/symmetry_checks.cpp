#include "symmetry_checks.h"

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

namespace ov9d::annotate {
namespace {

constexpr double kShownAngleDeg = 100;

std::string vec_text(const Vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "[%.3g, %.3g, %.3g]", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
    return text;
}

// The rotation's axis (sign: largest component positive) and angle in degrees.
void axis_and_angle(const Mat3& R, Vec3* axis, double* angle_deg) {
    const Eigen::AngleAxisd aa(R);
    *axis = aa.axis();
    int largest = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs((*axis)[i]) > std::abs((*axis)[largest]) + 1e-9) largest = i;
    double angle = aa.angle() * 180 / M_PI;
    if ((*axis)[largest] < 0) {
        *axis = -*axis;
        angle = 360 - angle;
    }
    *angle_deg = angle;
}

// A point of the axis of T = (R, t): the fixed point nearest the origin, solving (I − R) p = t in
// the plane perpendicular to the axis.
Vec3 axis_point(const RigidTransform& T, const Vec3& axis) {
    const Mat3 A = Mat3::Identity() - T.R + axis * axis.transpose();
    return A.colPivHouseholderQr().solve(T.t);
}

}  // namespace

std::vector<SymmetryCheck> symmetry_checks(const SymmetryAnnotation& a, size_t max_discrete) {
    std::vector<SymmetryCheck> checks;
    for (const ContinuousSymmetry& s : a.symmetries_continuous) {
        const Mat3 R = axis_angle(s.axis, kShownAngleDeg * M_PI / 180);
        checks.push_back({"continuous about " + vec_text(s.axis) + ", shown at 100°",
                          {R, s.offset - R * s.offset}});
    }
    for (size_t i = 0; i < a.symmetries_discrete.size() && i < max_discrete; ++i) {
        Vec3 axis;
        double angle;
        axis_and_angle(a.symmetries_discrete[i].R, &axis, &angle);
        char text[64];
        std::snprintf(text, sizeof text, "%.0f° about ", angle);
        checks.push_back({text + vec_text(axis), a.symmetries_discrete[i]});
    }
    return checks;
}

std::vector<PreviewAxis> drawn_axes(const SymmetryAnnotation& a) {
    std::vector<PreviewAxis> axes;
    auto add = [&axes](const Vec3& axis, const Vec3& offset) {
        for (const PreviewAxis& p : axes)
            if (std::abs(p.axis.normalized().dot(axis.normalized())) > std::cos(M_PI / 180)) return;
        axes.push_back({axis.normalized(), offset});
    };
    for (const ContinuousSymmetry& s : a.symmetries_continuous) add(s.axis, s.offset);
    for (const RigidTransform& T : a.symmetries_discrete) {
        Vec3 axis;
        double angle;
        axis_and_angle(T.R, &axis, &angle);
        add(axis, axis_point(T, axis));
    }
    return axes;
}

}  // namespace ov9d::annotate
