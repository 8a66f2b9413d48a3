// The convex hull of a point set, from Bullet's hull computer, in the stage's own terms.
#pragma once

#include <utility>
#include <vector>

#include "ov9d/core/transform.h"

namespace ov9d {

struct ConvexHull {
    std::vector<Vec3> vertices;  // the input points that are vertices, exactly as given
    // Each face: outward unit normal n and offset d, inside where n · p <= d.
    std::vector<std::pair<Vec3, double>> planes;
    Vec3 volume_centroid = Vec3::Zero();  // the vertices' mean when the hull is flat
};

// Of at least one point; coplanar points give a flat hull (planes both ways), collinear ones a
// degenerate one.
ConvexHull convex_hull(const std::vector<Vec3>& points);

}  // namespace ov9d
