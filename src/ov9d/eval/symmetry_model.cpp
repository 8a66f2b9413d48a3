#include "ov9d/eval/symmetry_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ov9d {
namespace {

constexpr double kDeg = 180.0 / M_PI;

double angle_between(const Vec3& a, const Vec3& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Axial height and radial distance of p about the line through `offset` along unit `axis`.
Eigen::Vector2d axial_radial(const Vec3& p, const Vec3& axis, const Vec3& offset) {
    const Vec3 d = p - offset;
    const double h = axis.dot(d);
    return {h, (d - h * axis).norm()};
}

}  // namespace

SymmetryModel symmetry_model(const ObjectInfo& info) {
    SymmetryModel s;
    s.symmetry_class = info.symmetry_class();
    const Vec3 c = info.bbox_min_mm + 0.5 * info.bbox_size_mm;
    s.discrete.push_back(RigidTransform::identity());
    for (const RigidTransform& S : info.symmetries_discrete)
        s.discrete.push_back({S.R, S.R * c + S.t - c});  // T(−c) ∘ S ∘ T(c)
    if (!info.symmetries_continuous.empty()) {
        s.continuous = true;
        s.axis = info.symmetries_continuous[0].axis.normalized();
        s.offset = info.symmetries_continuous[0].offset - c;
    }
    return s;
}

Pose9D box_pose(const ObjectInfo& info, const RigidTransform& cam_from_model) {
    Pose9D p;
    p.R = cam_from_model.R;
    p.t = cam_from_model * (info.bbox_min_mm + 0.5 * info.bbox_size_mm);
    p.size = info.bbox_size_mm;
    return p;
}

PoseError symmetric_pose_error(const SymmetryModel& sym, const RigidTransform& gt,
                               const RigidTransform& pred) {
    PoseError best{std::numeric_limits<double>::infinity(), 0};
    for (const RigidTransform& S : sym.discrete) {
        const RigidTransform copy = gt * S;
        PoseError e;
        if (sym.continuous) {
            e.rotation_deg = kDeg * angle_between(copy.R * sym.axis, pred.R * sym.axis);
            // The prediction's origin in the copy's frame, against the circle the origin
            // sweeps about the axis.
            const Vec3 q = copy.inverse() * pred.t;
            e.translation_mm = (axial_radial(q, sym.axis, sym.offset) -
                                axial_radial(Vec3::Zero(), sym.axis, sym.offset))
                                   .norm();
        } else {
            e.rotation_deg = kDeg * rotation_angle(copy.R.transpose() * pred.R);
            e.translation_mm = (copy.t - pred.t).norm();
        }
        if (e.rotation_deg < best.rotation_deg) best = e;
    }
    return best;
}

PoseError symmetric_relative_distance(const SymmetryModel& sym, const RigidTransform& rel_a,
                                      const RigidTransform& rel_b) {
    PoseError best{std::numeric_limits<double>::infinity(), 0};
    for (const RigidTransform& S : sym.discrete) {
        const RigidTransform b = S * rel_b;
        PoseError e;
        if (sym.continuous) {
            // rel ≅ Rot_axis ∘ rel: the axis seen from the predicted frame, and the predicted
            // origin's height and radius about the axis, are what stays.
            e.rotation_deg =
                kDeg * angle_between(rel_a.R.transpose() * sym.axis, b.R.transpose() * sym.axis);
            e.translation_mm = (axial_radial(rel_a.t, sym.axis, sym.offset) -
                                axial_radial(b.t, sym.axis, sym.offset))
                                   .norm();
        } else {
            e.rotation_deg = kDeg * rotation_angle(rel_a.R.transpose() * b.R);
            e.translation_mm = (rel_a.t - b.t).norm();
        }
        if (e.rotation_deg < best.rotation_deg) best = e;
    }
    return best;
}

}  // namespace ov9d
