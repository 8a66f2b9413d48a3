#include "ov9d/physics/hull_simplification.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "ov9d/physics/convex_hull.h"

namespace ov9d {
namespace {

using Points = std::vector<Vec3>;

// For each face, the vertex furthest outside it by more than `tolerance`, if any, as
// (distance, index): furthest first, each vertex once (for the face it is furthest outside).
std::vector<std::pair<double, int>> furthest_outside(const Points& vertices, const ConvexHull& hull,
                                                     double tolerance) {
    const auto& planes = hull.planes;
    std::vector<std::pair<double, int>> best(planes.size(), {tolerance, -1});
    for (int i = 0; i < int(vertices.size()); ++i) {
        int face = -1;
        double d = -std::numeric_limits<double>::infinity();
        for (int f = 0; f < int(planes.size()); ++f) {
            const double df = planes[f].first.dot(vertices[i]) - planes[f].second;
            if (df > d) d = df, face = f;
        }
        if (face >= 0 && d > best[face].first) best[face] = {d, i};
    }
    best.erase(std::remove_if(best.begin(), best.end(), [](const auto& b) { return b.second < 0; }),
               best.end());
    std::sort(best.begin(), best.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    return best;
}

// Grows `subset` (some of the hull's vertices) until its hull lies within `tolerance` of the
// full one or it has `cap` vertices: quickhull's refinement, stopped early. Each round adds the
// vertices furthest outside the subset's hull, at most one per face of it.
Points refined(const Points& vertices, Points subset, int cap, double tolerance) {
    for (;;) {
        const ConvexHull hull = convex_hull(subset);
        subset = hull.vertices;
        const int room = cap - int(subset.size());
        if (room <= 0) return subset;
        auto added = furthest_outside(vertices, hull, tolerance);
        if (added.empty()) return subset;
        // A quarter more per round at most: close to adding them one by one (the furthest
        // first), at a few rounds' cost.
        added.resize(std::min<std::size_t>(added.size(),
                                           std::min(room, std::max(4, int(subset.size()) / 4))));
        for (const auto& a : added) subset.push_back(vertices[a.second]);
    }
}

// How far the furthest of the vertices lies outside the subset's hull.
double outside_distance(const Points& vertices, const Points& subset) {
    const auto furthest = furthest_outside(vertices, convex_hull(subset), 0);
    return furthest.empty() ? 0 : furthest.front().first;
}

}  // namespace

Points support_points(const Points& points, int count) {
    const double golden_angle = M_PI * (3 - std::sqrt(5.0));
    std::vector<char> kept(points.size(), 0);
    for (int d = 0; d < count; ++d) {
        const double z = 1 - (2 * d + 1.0) / count;
        const double r = std::sqrt(1 - z * z);
        const Vec3 dir(r * std::cos(golden_angle * d), r * std::sin(golden_angle * d), z);
        int best = 0;
        for (int i = 1; i < int(points.size()); ++i)
            if (points[i].dot(dir) > points[best].dot(dir)) best = i;
        kept[best] = 1;
    }
    Points out;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (kept[i]) out.push_back(points[i]);
    return out;
}

Points simplified_hull(const Points& hull_vertices, int cap, double tolerance) {
    Points few = refined(hull_vertices, support_points(hull_vertices, 32), cap, tolerance);
    if (int(few.size()) < cap) return few;
    Points spread = refined(hull_vertices, support_points(hull_vertices, cap), cap, tolerance);
    return outside_distance(hull_vertices, spread) < outside_distance(hull_vertices, few) ? spread
                                                                                          : few;
}

}  // namespace ov9d
