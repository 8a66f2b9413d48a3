// The floor a `ground` background puts under a single object.
#pragma once

#include "ov9d/core/object_info.h"
#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"

namespace ov9d {

// A square of side 20 diagonals orthogonal to `up`, touching the object's bbox from below, of
// Lambertian `albedo` (no specular lobe), in the object's model frame.
Mesh ground_plane(const ObjectInfo& info, const Vec3& up, const Vec3& albedo);

}  // namespace ov9d
