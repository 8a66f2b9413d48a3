#include "ov9d/eval/convex_polyhedron.h"

#include <algorithm>
#include <cmath>

namespace ov9d {

ConvexPolyhedron box_polyhedron(const Mat3& R, const Vec3& t, const Vec3& size) {
    const Vec3 h = 0.5 * size;
    auto corner = [&](int sx, int sy, int sz) {
        return Vec3(R * Vec3(sx * h.x(), sy * h.y(), sz * h.z()) + t);
    };
    ConvexPolyhedron p;
    // Counter-clockwise seen from outside: (b − a) × (c − a) points outward.
    p.faces = {
        {corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(1, -1, 1)},      // +x
        {corner(-1, -1, -1), corner(-1, -1, 1), corner(-1, 1, 1), corner(-1, 1, -1)},  // −x
        {corner(-1, 1, -1), corner(-1, 1, 1), corner(1, 1, 1), corner(1, 1, -1)},      // +y
        {corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), corner(-1, -1, 1)},  // −y
        {corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1)},      // +z
        {corner(-1, -1, -1), corner(-1, 1, -1), corner(1, 1, -1), corner(1, -1, -1)},  // −z
    };
    return p;
}

ConvexPolyhedron clip(const ConvexPolyhedron& poly, const Vec3& normal, double offset, double eps) {
    double max_d = -INFINITY, min_d = INFINITY;
    for (const auto& face : poly.faces)
        for (const Vec3& v : face) {
            const double d = normal.dot(v) - offset;
            max_d = std::max(max_d, d);
            min_d = std::min(min_d, d);
        }
    if (poly.faces.empty() || max_d <= eps) return poly;  // nothing beyond the plane
    if (min_d >= -eps) return {};                         // nothing inside it

    ConvexPolyhedron out;
    std::vector<Vec3> cut;  // points on the plane: the new face's vertices, unordered
    for (const auto& face : poly.faces) {
        std::vector<Vec3> kept;
        const std::size_t n = face.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3& a = face[i];
            const Vec3& b = face[(i + 1) % n];
            const double da = normal.dot(a) - offset, db = normal.dot(b) - offset;
            if (da <= 0) kept.push_back(a);
            if (da <= 0 && std::abs(da) <= eps) cut.push_back(a);
            if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
                const Vec3 x = a + (b - a) * (da / (da - db));
                kept.push_back(x);
                cut.push_back(x);
            }
        }
        if (kept.size() >= 3) out.faces.push_back(std::move(kept));
    }
    if (cut.size() >= 3) {
        // Order the cut's points counter-clockwise about the normal (outward for the new face).
        Vec3 centre = Vec3::Zero();
        for (const Vec3& c : cut) centre += c;
        centre /= double(cut.size());
        const Vec3 u =
            (std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(normal).normalized();
        const Vec3 v = normal.normalized().cross(u);
        std::vector<std::pair<double, Vec3>> by_angle;
        for (const Vec3& c : cut)
            by_angle.emplace_back(std::atan2((c - centre).dot(v), (c - centre).dot(u)), c);
        std::sort(by_angle.begin(), by_angle.end(),
                  [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<Vec3> face;
        for (const auto& [angle, c] : by_angle)
            if (face.empty() || (c - face.back()).norm() > eps) face.push_back(c);
        if (face.size() >= 3 && (face.front() - face.back()).norm() <= eps) face.pop_back();
        if (face.size() >= 3) out.faces.push_back(std::move(face));
    }
    return out;
}

double volume(const ConvexPolyhedron& poly) {
    // Σ over faces of the signed volumes of the tetrahedra (origin', triangle fan), taken about
    // a vertex of the polyhedron so that far-away boxes keep their precision.
    if (poly.faces.empty()) return 0.0;
    const Vec3 o = poly.faces[0][0];
    double v6 = 0;
    for (const auto& face : poly.faces) {
        const Vec3 a = face[0] - o;
        for (std::size_t i = 1; i + 1 < face.size(); ++i)
            v6 += a.dot((face[i] - o).cross(face[i + 1] - o));
    }
    return std::max(0.0, v6 / 6.0);
}

}  // namespace ov9d
