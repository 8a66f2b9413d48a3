// Symmetry-aware errors and IoU: a continuous-symmetric object turned about its axis has no
// error, a 2-fold one flipped neither, the axis comes from the annotation (not a fixed y), and
// symmetries off the bbox centre move with it.
#include <gtest/gtest.h>

#include <cmath>

#include "ov9d/eval/symmetric_iou.h"
#include "ov9d/eval/symmetry_model.h"

namespace ov9d {
namespace {

ObjectInfo object(const Vec3& size) {
    ObjectInfo info;
    info.obj_id = 1;
    info.bbox_min_mm = -0.5 * size;
    info.bbox_size_mm = size;
    return info;
}

const RigidTransform kGt{axis_angle(Vec3(0.3, 1, -0.2), 0.9), Vec3(20, -10, 700)};

TEST(SymmetricPoseError, ContinuousAboutTheAnnotatedAxisIsFree) {
    ObjectInfo can = object(Vec3(60, 60, 120));
    can.symmetries_continuous.push_back({Vec3(0, 0, 1), Vec3::Zero()});  // z, not y
    const SymmetryModel sym = symmetry_model(can);
    const RigidTransform turned{kGt.R * axis_angle(Vec3::UnitZ(), 1.234), kGt.t};
    const PoseError e = symmetric_pose_error(sym, kGt, turned);
    EXPECT_NEAR(e.rotation_deg, 0, 1e-6);
    EXPECT_NEAR(e.translation_mm, 0, 1e-9);
    // Turning about y is an error of exactly that angle (the z axis tilts by it).
    const RigidTransform tilted{kGt.R * axis_angle(Vec3::UnitY(), 0.2), kGt.t};
    EXPECT_NEAR(symmetric_pose_error(sym, kGt, tilted).rotation_deg, 0.2 * 180 / M_PI, 1e-9);
    // Without the symmetry, the turn is the full angle.
    EXPECT_NEAR(
        symmetric_pose_error(symmetry_model(object(Vec3(60, 60, 120))), kGt, turned).rotation_deg,
        1.234 * 180 / M_PI, 1e-9);
    // The IoU takes the best turn: the turned box is the same box.
    Pose9D gt{kGt.R, kGt.t, can.bbox_size_mm}, pred{turned.R, turned.t, can.bbox_size_mm};
    pred.size = Vec3(60, 60, 120);
    EXPECT_NEAR(symmetric_iou(sym, gt, pred), 1.0, 1e-6);
}

TEST(SymmetricPoseError, TwoFoldFlipIsFree) {
    ObjectInfo box = object(Vec3(100, 50, 30));
    box.symmetries_discrete.push_back({axis_angle(Vec3::UnitY(), M_PI), Vec3::Zero()});
    const SymmetryModel sym = symmetry_model(box);
    const RigidTransform flipped{kGt.R * axis_angle(Vec3::UnitY(), M_PI), kGt.t};
    EXPECT_NEAR(symmetric_pose_error(sym, kGt, flipped).rotation_deg, 0, 1e-6);
    const RigidTransform quarter{kGt.R * axis_angle(Vec3::UnitY(), M_PI / 2), kGt.t};
    EXPECT_NEAR(symmetric_pose_error(sym, kGt, quarter).rotation_deg, 90, 1e-9);
}

TEST(SymmetryModel, SymmetriesMoveToTheBoxCentre) {
    // A BOP model whose origin is 10 mm below its box centre, symmetric about its own z axis
    // through the origin: about the centre, the same axis through (0, 0, 0).
    ObjectInfo info;
    info.bbox_min_mm = Vec3(-30, -30, -50);
    info.bbox_size_mm = Vec3(60, 60, 120);  // centre (0, 0, 10)
    info.symmetries_continuous.push_back({Vec3(0, 0, 2), Vec3::Zero()});
    info.symmetries_discrete.push_back({axis_angle(Vec3::UnitX(), M_PI), Vec3(0, 0, 20)});
    const SymmetryModel s = symmetry_model(info);
    EXPECT_NEAR((s.axis - Vec3::UnitZ()).norm(), 0, 1e-12);
    EXPECT_NEAR((s.offset - Vec3(0, 0, -10)).norm(), 0, 1e-12);
    // The flip about x maps z = 10 (the centre) to z' = −10 + 20 = 10: about the centre it is
    // a flip through the centre.
    EXPECT_NEAR(s.discrete[1].t.norm(), 0, 1e-12);
    const Pose9D p = box_pose(info, RigidTransform{Mat3::Identity(), Vec3(0, 0, 500)});
    EXPECT_NEAR((p.t - Vec3(0, 0, 510)).norm(), 0, 1e-12);
}

TEST(SymmetricRelativeDistance, ConstantOffsetsAreTheSameRelativePose) {
    const SymmetryModel none = symmetry_model(object(Vec3(1, 2, 3)));
    const RigidTransform rel{axis_angle(Vec3(1, 0, 0), 0.5), Vec3(5, 0, 0)};
    const PoseError d = symmetric_relative_distance(none, rel, rel);
    EXPECT_NEAR(d.rotation_deg, 0, 1e-9);
    EXPECT_NEAR(d.translation_mm, 0, 1e-12);
    ObjectInfo can = object(Vec3(60, 60, 120));
    can.symmetries_continuous.push_back({Vec3(0, 0, 1), Vec3::Zero()});
    // Left-multiplied by a turn about the axis, a relative pose is the same modulo symmetry.
    const RigidTransform turned =
        RigidTransform{axis_angle(Vec3::UnitZ(), 2.0), Vec3::Zero()} * rel;
    const PoseError dc = symmetric_relative_distance(symmetry_model(can), rel, turned);
    EXPECT_NEAR(dc.rotation_deg, 0, 1e-6);
    EXPECT_NEAR(dc.translation_mm, 0, 1e-9);
}

}  // namespace
}  // namespace ov9d
