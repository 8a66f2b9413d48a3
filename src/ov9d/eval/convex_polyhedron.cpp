#include "ov9d/eval/convex_polyhedron.h"

#include <algorithm>
#include <cmath>

namespace ov9d {
namespace {

void push(ConvexFace* f, const Vec3& v) {
    if (f->count < int(f->vertex.size())) f->vertex[f->count++] = v;
}

}  // namespace

ConvexPolyhedron box_polyhedron(const Mat3& R, const Vec3& t, const Vec3& size) {
    const Vec3 h = 0.5 * size;
    auto corner = [&](int sx, int sy, int sz) {
        return Vec3(R * Vec3(sx * h.x(), sy * h.y(), sz * h.z()) + t);
    };
    // Counter-clockwise seen from outside: (b − a) × (c − a) points outward.
    const int faces[6][4][3] = {
        {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}},      // +x
        {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},  // −x
        {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}},      // +y
        {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},  // −y
        {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},      // +z
        {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}},  // −z
    };
    ConvexPolyhedron p;
    p.count = 6;
    for (int f = 0; f < 6; ++f) {
        p.face[f].count = 4;
        for (int v = 0; v < 4; ++v)
            p.face[f].vertex[v] = corner(faces[f][v][0], faces[f][v][1], faces[f][v][2]);
    }
    return p;
}

namespace {

// The new face a clip makes: the points it cut on the plane, ordered counter-clockwise about the
// normal (outward for the new face), near-duplicates dropped.
ConvexFace cut_face(const std::array<Vec3, 64>& cut_points, int n_cut, const Vec3& normal,
                    double eps) {
    ConvexFace cut;
    Vec3 centre = Vec3::Zero();
    for (int i = 0; i < n_cut; ++i) centre += cut_points[i];
    centre /= double(n_cut);
    const Vec3 u =
        (std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(normal).normalized();
    const Vec3 v = normal.normalized().cross(u);
    std::array<std::pair<double, int>, 64> by_angle;
    for (int i = 0; i < n_cut; ++i)
        by_angle[i] = {std::atan2((cut_points[i] - centre).dot(v), (cut_points[i] - centre).dot(u)),
                       i};
    std::sort(by_angle.begin(), by_angle.begin() + n_cut);
    for (int i = 0; i < n_cut; ++i) {
        const Vec3& c = cut_points[by_angle[i].second];
        if (cut.count == 0 || (c - cut.vertex[cut.count - 1]).norm() > eps) push(&cut, c);
    }
    if (cut.count >= 3 && (cut.vertex[0] - cut.vertex[cut.count - 1]).norm() <= eps) --cut.count;
    return cut;
}

}  // namespace

ConvexPolyhedron clip(const ConvexPolyhedron& poly, const Vec3& normal, double offset, double eps) {
    double max_d = -INFINITY, min_d = INFINITY;
    for (int f = 0; f < poly.count; ++f)
        for (int i = 0; i < poly.face[f].count; ++i) {
            const double d = normal.dot(poly.face[f].vertex[i]) - offset;
            max_d = std::max(max_d, d);
            min_d = std::min(min_d, d);
        }
    if (poly.empty() || max_d <= eps) return poly;  // nothing beyond the plane
    if (min_d >= -eps) return {};                   // nothing inside it

    ConvexPolyhedron out;
    std::array<Vec3, 64> cut_points;  // points on the plane: the new face's vertices, unordered
    int n_cut = 0;
    auto add_cut = [&](const Vec3& p) {
        if (n_cut < int(cut_points.size())) cut_points[n_cut++] = p;
    };
    for (int f = 0; f < poly.count; ++f) {
        const ConvexFace& face = poly.face[f];
        ConvexFace kept;
        const int n = face.count;
        for (int i = 0; i < n; ++i) {
            const Vec3& a = face.vertex[i];
            const Vec3& b = face.vertex[(i + 1) % n];
            const double da = normal.dot(a) - offset, db = normal.dot(b) - offset;
            if (da <= 0) push(&kept, a);
            if (da <= 0 && std::abs(da) <= eps) add_cut(a);
            if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
                const Vec3 x = a + (b - a) * (da / (da - db));
                push(&kept, x);
                add_cut(x);
            }
        }
        if (kept.count >= 3 && out.count < int(out.face.size())) out.face[out.count++] = kept;
    }
    if (n_cut >= 3 && out.count < int(out.face.size())) {
        const ConvexFace cut = cut_face(cut_points, n_cut, normal, eps);
        if (cut.count >= 3) out.face[out.count++] = cut;
    }
    return out;
}

double volume(const ConvexPolyhedron& poly) {
    // Σ over faces of the signed volumes of the tetrahedra (origin', triangle fan), taken about
    // a vertex of the polyhedron so that far-away boxes keep their precision.
    if (poly.empty()) return 0.0;
    const Vec3 o = poly.face[0].vertex[0];
    double v6 = 0;
    for (int f = 0; f < poly.count; ++f) {
        const ConvexFace& face = poly.face[f];
        const Vec3 a = face.vertex[0] - o;
        for (int i = 1; i + 1 < face.count; ++i)
            v6 += a.dot((face.vertex[i] - o).cross(face.vertex[i + 1] - o));
    }
    return std::max(0.0, v6 / 6.0);
}

}  // namespace ov9d
