#include "ov9d/eval/box_iou.h"

#include <algorithm>

#include "ov9d/eval/convex_polyhedron.h"

namespace ov9d {

std::array<Vec3, 8> box_corners(const Pose9D& box) {
    std::array<Vec3, 8> c;
    for (int i = 0; i < 8; ++i) {
        const Vec3 s(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
        c[i] = box.R * s.cwiseProduct(box.size) + box.t;
    }
    return c;
}

namespace {

double aabb_iou(const Pose9D& a, const Pose9D& b) {
    auto bounds = [](const Pose9D& box, Vec3* lo, Vec3* hi) {
        // Half-extents of a rotated box along the camera axes: |R| · size / 2.
        const Vec3 h = box.R.cwiseAbs() * (0.5 * box.size);
        *lo = box.t - h;
        *hi = box.t + h;
    };
    Vec3 alo, ahi, blo, bhi;
    bounds(a, &alo, &ahi);
    bounds(b, &blo, &bhi);
    const Vec3 overlap = (ahi.cwiseMin(bhi) - alo.cwiseMax(blo)).cwiseMax(0.0);
    const double inter = overlap.prod();
    const double uni = (ahi - alo).prod() + (bhi - blo).prod() - inter;
    return uni > 0 ? inter / uni : 0.0;
}

}  // namespace

double box_iou(const Pose9D& a, const Pose9D& b, IouKind kind) {
    const double va = a.size.prod(), vb = b.size.prod();
    if (!(va > 0) || !(vb > 0)) return 0.0;
    if (kind == IouKind::Aabb) return aabb_iou(a, b);
    // Clip b by a's six planes, in a's frame (where they are ±x, ±y, ±z at the half-extents).
    const Mat3 Rt = a.R.transpose();
    ConvexPolyhedron p = box_polyhedron(Rt * b.R, Rt * (b.t - a.t), b.size);
    const double eps = 1e-9 * std::max(a.size.maxCoeff(), b.size.maxCoeff());
    for (int axis = 0; axis < 3 && !p.empty(); ++axis) {
        const Vec3 n = Vec3::Unit(axis);
        p = clip(p, n, 0.5 * a.size[axis], eps);
        p = clip(p, -n, 0.5 * a.size[axis], eps);
    }
    const double inter = std::min({volume(p), va, vb});
    const double uni = va + vb - inter;
    return uni > 0 ? inter / uni : 0.0;
}

}  // namespace ov9d
