// A canonical model: the mesh in the model frame (mm, origin at the bbox centre, source axes)
// and its models_info (bbox, diameter) as bop_toolkit computes it.
#pragma once

#include <string>

#include "ov9d/core/object_info.h"
#include "ov9d/mesh/mesh.h"
#include "ov9d/mesh/mesh_unit.h"

namespace ov9d {

struct Model {
    Mesh mesh;
    ObjectInfo info;  // bbox_min_mm = -bbox_size_mm / 2 after canonicalisation
    UnitChoice unit;  // the scale applied to the file's coordinates, and why
};

// Scales positions by `scale_to_mm`, moves the origin to the bounding-box centre, leaves the
// axes alone; fills info's bbox and diameter (obj_id, name, category are left to the caller).
// Takes the scale as given, whatever the mesh declares; load_model() chooses it.
Model canonicalize(Mesh mesh, double scale_to_mm);

// bbox (min and size) of the positions.
void bounding_box(const std::vector<Eigen::Vector3f>& positions, Eigen::Vector3d* min,
                  Eigen::Vector3d* size);

// Largest distance between two of the points, exact: points that cannot beat a quick lower
// bound are dropped, qhull's convex hull cuts the rest to hull vertices, and a branch-and-bound
// pair search finishes. An elongated 1M-vertex scan takes well under a second; a near-perfect
// sphere (every point on the hull, every antipodal pair nearly tied) is the slow case, ~20 s
// for 1M points.
double diameter(const std::vector<Eigen::Vector3f>& points);

}  // namespace ov9d
