// An object's symmetries as the evaluator uses them: in the frame of its bounding-box centre
// (the frame 9D poses live in), the identity first, and the first continuous symmetry if any.
#pragma once

#include <vector>

#include "ov9d/core/object_info.h"
#include "ov9d/core/pose9d.h"

namespace ov9d {

struct SymmetryModel {
    SymmetryClass symmetry_class = SymmetryClass::None;
    std::vector<RigidTransform> discrete;  // model_from_model, identity first
    bool continuous = false;
    Vec3 axis = Vec3::UnitY();   // unit, model frame (bbox-centred)
    Vec3 offset = Vec3::Zero();  // a point of the axis, mm
};

// From models_info: BOP's symmetries move from the model's origin to its bbox centre
// c = min + size/2 (S' = T(−c) ∘ S ∘ T(c)); ov9d's own models have c = 0.
SymmetryModel symmetry_model(const ObjectInfo& info);

// The pose of the object's bbox centre (the 9D pose) from a BOP pose of its model frame.
Pose9D box_pose(const ObjectInfo& info, const RigidTransform& cam_from_model);

// Rotation error in degrees between ground truth and prediction, the least over the symmetric
// copies of the ground truth: discrete → min over S of ∠(R_gt·S, R_pred); continuous → the
// angle between the axis under both rotations (min over the discrete copies too, so a flip of
// the axis counts as symmetric when the object has it). Also the translation error (mm) of
// the closest symmetric copy: the translation under the S that gives the rotation error; for a
// continuous symmetry about an axis off the origin, the distance to the circle the origin
// sweeps.
struct PoseError {
    double rotation_deg = 0;
    double translation_mm = 0;
};
PoseError symmetric_pose_error(const SymmetryModel& sym, const RigidTransform& gt,
                               const RigidTransform& pred);

// The same distance between two relative poses rel = gt⁻¹ ∘ pred (predicted frame → object
// frame), modulo the object's symmetries acting on the left (rel ≅ S ∘ rel).
PoseError symmetric_relative_distance(const SymmetryModel& sym, const RigidTransform& rel_a,
                                      const RigidTransform& rel_b);

}  // namespace ov9d
