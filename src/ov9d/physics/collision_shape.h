// The collision shape of a mesh: the convex hull of its vertices, simplified where it has many.
// Bullet adds the collision margin around it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"

namespace ov9d {

struct CollisionHull {
    std::vector<Vec3> vertices_mm;          // hull vertices, model frame
    double margin_mm = 0;                   // the collision surface is this far outside the hull
    Vec3 centre_of_mass_mm = Vec3::Zero();  // of the hull's volume, model frame (uniform density)
};

// At most this many of the hull's vertices are kept, fewer where fewer come within a quarter
// millimetre of the full hull (the test meshes need 42 to 434; a smooth 250 mm sphere needs all
// and comes within 0.7 mm): Bullet's support function, which every contact query calls,
// visits every one.
constexpr int kMaxHullVertices = 768;

// The hull of the vertices the mesh's triangles use, or nullopt with `why_not` ("no triangles",
// "all points collinear") when they span no area. Coplanar points make a flat hull, which the
// margin thickens into a plate. The vertices must be finite (the caller checks). Milliseconds
// for the test meshes, under a second for a million points all on the hull (a sphere, the
// worst case).
std::optional<CollisionHull> collision_hull(const Mesh& mesh, double margin_mm,
                                            std::string* why_not);

}  // namespace ov9d
