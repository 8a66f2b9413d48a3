#include "ov9d/physics/collision_shape.h"

#include <algorithm>

#include "ov9d/physics/convex_hull.h"
#include "ov9d/physics/hull_simplification.h"

namespace ov9d {
namespace {

using Points = std::vector<Vec3>;

// How far the simplified hull may fall inside the full one: well under the 1 mm margin Bullet
// adds around it, so the collision shape still holds the whole mesh.
constexpr double kSimplifyTolerance_mm = 0.25;
// Meshes with more points are first cut to the furthest in each of a fine grid of directions.
constexpr int kBinAbovePoints = 50000;

// The vertices the triangles use, each once, in index order (so the hull is deterministic).
Points used_vertices(const Mesh& mesh) {
    std::vector<char> used(mesh.positions.size(), 0);
    for (const Eigen::Vector3i& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) used[t[k]] = 1;
    Points points;
    for (std::size_t i = 0; i < used.size(); ++i)
        if (used[i]) points.push_back(mesh.positions[i].cast<double>());
    return points;
}

// Of many points, the one furthest from their bounding box's centre in each cell of a cube map
// of directions (6 × 64 × 64): linear time, and for a 250 mm scan within about 0.01 mm of the
// hull (a cell spans 3 mm of its surface), so the exact hull takes thousands of points, not
// millions.
Points direction_binned(const Points& points) {
    constexpr int kCells = 64;
    Vec3 lo = points[0], hi = points[0];
    for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Vec3 centre = (lo + hi) / 2;
    std::vector<int> best(6 * kCells * kCells, -1);
    std::vector<double> distance(best.size(), -1);
    for (int i = 0; i < int(points.size()); ++i) {
        const Vec3 d = points[i] - centre;
        int axis;
        const double major = d.cwiseAbs().maxCoeff(&axis);
        if (major == 0) continue;
        const int face = 2 * axis + (d[axis] < 0);
        const auto cell = [&](int k) {
            return std::min(kCells - 1, int((d[k] / major + 1) / 2 * kCells));
        };
        const int bin = (face * kCells + cell((axis + 1) % 3)) * kCells + cell((axis + 2) % 3);
        if (d.squaredNorm() > distance[bin]) distance[bin] = d.squaredNorm(), best[bin] = i;
    }
    std::sort(best.begin(), best.end());  // input order, so the hull is deterministic
    Points out;
    for (int i : best)
        if (i >= 0) out.push_back(points[i]);
    return out;
}

int farthest_from(const Points& points, const Vec3& from) {
    int best = 0;
    for (int i = 1; i < int(points.size()); ++i)
        if ((points[i] - from).squaredNorm() > (points[best] - from).squaredNorm()) best = i;
    return best;
}

// Whether the points lie on one line (or one point), relative to their extent: then no hull
// has an area, and a margin alone would make a needle Bullet handles badly.
bool collinear(const Points& points) {
    const Vec3 a = points[farthest_from(points, points[0])];
    const Vec3 b = points[farthest_from(points, a)];
    const double length = (b - a).norm();
    if (length == 0) return true;
    const Vec3 dir = (b - a) / length;
    double off_line = 0;
    for (const Vec3& p : points) off_line = std::max(off_line, (p - a).cross(dir).norm());
    return off_line <= 1e-6 * length;
}

}  // namespace

std::optional<CollisionHull> collision_hull(const Mesh& mesh, double margin_mm,
                                            std::string* why_not) {
    if (mesh.triangles.empty()) {
        *why_not = "no triangles";
        return std::nullopt;
    }
    Points points = used_vertices(mesh);
    if (collinear(points)) {
        *why_not = "all points collinear";
        return std::nullopt;
    }
    if (int(points.size()) > kBinAbovePoints) points = direction_binned(points);
    const ConvexHull hull = convex_hull(
        simplified_hull(convex_hull(points).vertices, kMaxHullVertices, kSimplifyTolerance_mm));
    CollisionHull out;
    out.vertices_mm = hull.vertices;
    out.margin_mm = margin_mm;
    out.centre_of_mass_mm = hull.volume_centroid;
    return out;
}

}  // namespace ov9d
