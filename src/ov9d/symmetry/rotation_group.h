// The finite group a set of rotations generates: what BOP's symmetries_discrete must list (every
// element but the identity), given the axes and orders a search found.
#pragma once

#include <vector>

#include "ov9d/core/transform.h"

namespace ov9d {

// Every product of the generators, deduplicated within `tolerance_rad` (rotation angle of
// a⁻¹b), the identity first. Stops at `max_elements` (the icosahedral group has 60), which a
// set of generators reaches only when approximate axes fail to close into a group.
std::vector<Mat3> rotation_group(const std::vector<Mat3>& generators, double tolerance_rad = 0.02,
                                 size_t max_elements = 120);

}  // namespace ov9d
