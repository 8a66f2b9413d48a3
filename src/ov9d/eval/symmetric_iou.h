// 3D IoU modulo the object's symmetries: the symmetric copy of the ground-truth box that
// overlaps the prediction most.
#pragma once

#include "ov9d/eval/box_iou.h"
#include "ov9d/eval/symmetry_model.h"

namespace ov9d {

// Discrete: max over the copies gt ∘ S. Continuous: max over rotations about the axis, by 12
// steps (over a half turn when the axis is one of the box's, else a full one) and then a
// golden-section search around the best (the overlap varies smoothly with the angle), for
// each discrete copy.
double symmetric_iou(const SymmetryModel& sym, const Pose9D& gt, const Pose9D& pred,
                     IouKind kind = IouKind::Oriented);

}  // namespace ov9d
