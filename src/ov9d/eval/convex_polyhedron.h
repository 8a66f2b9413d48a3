// Convex polyhedra as lists of face polygons, clipped by half-spaces: what the exact IoU of two
// oriented boxes needs (their intersection is one box clipped by the other's six planes).
// Fixed capacity, no allocation: a box cut by six planes has at most 12 faces of at most 12
// vertices, and the evaluator computes millions of these.
#pragma once

#include <array>

#include "ov9d/core/transform.h"

namespace ov9d {

struct ConvexFace {
    int count = 0;
    std::array<Vec3, 16> vertex;  // counter-clockwise seen from outside
};

struct ConvexPolyhedron {
    int count = 0;
    std::array<ConvexFace, 16> face;
    bool empty() const { return count == 0; }
};

// The box [−size/2, size/2] in its own frame, mapped by (R, t).
ConvexPolyhedron box_polyhedron(const Mat3& R, const Vec3& t, const Vec3& size);

// Keeps the part where normal · x ≤ offset, closing the cut with a new face. `eps` (length)
// decides which vertices lie on the plane: a plane that cuts nothing leaves the polyhedron
// as it is, and one that leaves nothing gives an empty one (no faces), so touching or
// coincident faces are neither lost nor counted twice.
ConvexPolyhedron clip(const ConvexPolyhedron& poly, const Vec3& normal, double offset, double eps);

// By the divergence theorem over the faces; 0 for an empty polyhedron.
double volume(const ConvexPolyhedron& poly);

}  // namespace ov9d
