// Fewer vertices for a convex hull, within a distance of it: every contact query Bullet makes
// visits every vertex of a hull.
#pragma once

#include <vector>

#include "ov9d/core/transform.h"

namespace ov9d {

// A subset of a hull's vertices whose hull lies within `tolerance` of the full one, or, where
// that takes more than `cap`, the better of two subsets of at most `cap`: refined from the
// support points of a few directions (few vertices where few will do), and refined from those
// of `cap` directions (on a smooth scan, evenly spread vertices beat refinement's last,
// unfinished round). Deterministic.
std::vector<Vec3> simplified_hull(const std::vector<Vec3>& hull_vertices, int cap,
                                  double tolerance);

// Of the points, the one furthest along each of `count` directions spread evenly over the sphere
// (a Fibonacci lattice), each once, in input order.
std::vector<Vec3> support_points(const std::vector<Vec3>& points, int count);

}  // namespace ov9d
