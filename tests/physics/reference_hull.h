// An inside test for convex hulls that shares nothing with the physics stage: qhull's facets as
// half-spaces, so a test of Bullet's results is not a test of Bullet against itself.
#pragma once

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <libqhull_r/libqhull_r.h>

#include "ov9d/core/transform.h"

namespace ov9d::test {

struct HalfSpace {
    Vec3 normal;        // unit, outward
    double offset = 0;  // inside: normal · p + offset <= 0
};

// The convex hull of the points as half-spaces (qhull, full-dimensional input only).
inline std::vector<HalfSpace> reference_hull(const std::vector<Vec3>& points) {
    std::vector<coordT> coords;
    for (const Vec3& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    auto storage = std::make_unique<qhT>();
    qhT* qh = storage.get();
    qh_zero(qh, stderr);
    char options[] = "qhull Qt";
    const int exitcode =
        qh_new_qhull(qh, 3, int(points.size()), coords.data(), False, options, nullptr, stderr);
    std::vector<HalfSpace> out;
    if (exitcode == 0) {
        facetT* facet;
        FORALLfacets {
            out.push_back(
                {Vec3(facet->normal[0], facet->normal[1], facet->normal[2]), facet->offset});
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    if (out.empty()) throw std::runtime_error("qhull failed");
    return out;
}

// How deep p lies inside the hull (> 0), or minus a lower bound on its distance outside (< 0).
inline double depth_inside(const std::vector<HalfSpace>& hull, const Vec3& p) {
    double outside = -std::numeric_limits<double>::infinity();
    for (const HalfSpace& h : hull) outside = std::max(outside, h.normal.dot(p) + h.offset);
    return -outside;
}

}  // namespace ov9d::test
