// What the object page shows for an annotation: the axes to draw over the object, and one
// picture per symmetry it lists (the object moved by it beside the original), so a person sees
// whether each holds.
#pragma once

#include <string>
#include <vector>

#include "ov9d/generate/symmetry_preview.h"
#include "ov9d/symmetry/annotation_file.h"

namespace ov9d::annotate {

struct SymmetryCheck {
    std::string label;  // "continuous about [0, 0, 1], shown at 100°", "180° about [1, 0, 0]"
    RigidTransform model_from_model;
};

// A continuous axis is shown turned by 100° (no small order divides it); each discrete
// symmetry as itself, the first `max_discrete` of them.
std::vector<SymmetryCheck> symmetry_checks(const SymmetryAnnotation& a, size_t max_discrete = 12);

// Each distinct rotation axis of the annotation's symmetries, through its offset.
std::vector<PreviewAxis> drawn_axes(const SymmetryAnnotation& a);

}  // namespace ov9d::annotate
