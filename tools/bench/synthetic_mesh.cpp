#include "synthetic_mesh.h"

#include <cmath>

namespace ov9d {

Mesh bumpy_sphere(int rings, int segments, double radius_mm) {
    Mesh m;
    m.source = "bumpy_sphere";
    auto radius = [&](double theta, double phi) {
        return radius_mm * (1.0 + 0.03 * std::sin(9 * theta) * std::sin(7 * phi));
    };
    auto point = [&](double theta, double phi) {
        const double r = radius(theta, phi);
        return Eigen::Vector3f(float(r * std::sin(theta) * std::cos(phi)),
                               float(r * std::sin(theta) * std::sin(phi)),
                               float(r * std::cos(theta)));
    };
    // Vertices: the two poles, then rings 1 .. rings−1 of `segments` each.
    m.positions.push_back(point(0, 0));
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < segments; ++j)
            m.positions.push_back(point(M_PI * i / rings, 2 * M_PI * j / segments));
    m.positions.push_back(point(M_PI, 0));
    const int south = int(m.positions.size()) - 1;
    auto ring_vertex = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
    auto uv = [&](int i, int j) { return Eigen::Vector2f(float(j) / segments, float(i) / rings); };
    auto add = [&](int a, int b, int c, Eigen::Vector2f ua, Eigen::Vector2f ub,
                   Eigen::Vector2f uc) {
        m.triangles.emplace_back(a, b, c);
        m.corner_uvs.insert(m.corner_uvs.end(), {ua, ub, uc});
    };
    for (int j = 0; j < segments; ++j) {
        add(0, ring_vertex(1, j), ring_vertex(1, j + 1), uv(0, j), uv(1, j), uv(1, j + 1));
        add(south, ring_vertex(rings - 1, j + 1), ring_vertex(rings - 1, j), uv(rings, j),
            uv(rings - 1, j + 1), uv(rings - 1, j));
    }
    for (int i = 1; i + 1 < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const int a = ring_vertex(i, j), b = ring_vertex(i + 1, j);
            const int c = ring_vertex(i + 1, j + 1), d = ring_vertex(i, j + 1);
            add(a, b, c, uv(i, j), uv(i + 1, j), uv(i + 1, j + 1));
            add(a, c, d, uv(i, j), uv(i + 1, j + 1), uv(i, j + 1));
        }
    m.triangle_materials.assign(m.triangles.size(), 0);
    m.materials.resize(1);
    m.materials[0].base_color_factor = Eigen::Vector4f(0.6f, 0.6f, 0.6f, 1.0f);
    return m;
}

}  // namespace ov9d
