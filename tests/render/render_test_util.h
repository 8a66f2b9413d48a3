// Small scenes built in the tests: planes, spheres, cameras.
#pragma once

#include <cmath>

#include "ov9d/core/camera.h"
#include "ov9d/mesh/mesh.h"

namespace ov9d::test {

// A square of side `size_mm` in the model's z = 0 plane, centred at the origin, normal +z,
// UVs (0,0) at (−x, +y)... (u along +x, v along −y), two triangles.
inline Mesh square_mesh(double size_mm) {
    Mesh m;
    m.source = "square";
    const float h = float(size_mm / 2);
    m.positions = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.corner_uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 1}, {1, 0}, {0, 0}};
    m.triangle_materials = {0, 0};
    m.materials.resize(1);
    return m;
}

// A UV sphere of radius r centred at the origin, `rings` × `segments` quads as triangle pairs
// (those at the poles degenerate); with `smooth`, radial vertex normals, as a scan would carry.
inline Mesh uv_sphere_mesh(double r, int rings, int segments, bool smooth = false) {
    Mesh mesh;
    mesh.source = "sphere";
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double theta = M_PI * i / rings, phi = 2 * M_PI * j / segments;
            mesh.positions.emplace_back(float(r * std::sin(theta) * std::cos(phi)),
                                        float(r * std::sin(theta) * std::sin(phi)),
                                        float(r * std::cos(theta)));
        }
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const int a = i * segments + j, b = i * segments + (j + 1) % segments;
            mesh.triangles.emplace_back(a, a + segments, b);
            mesh.triangles.emplace_back(b, a + segments, b + segments);
        }
    mesh.triangle_materials.assign(mesh.triangles.size(), 0);
    mesh.materials.resize(1);
    if (smooth)
        for (const Eigen::Vector3i& tri : mesh.triangles)
            for (int k = 0; k < 3; ++k)
                mesh.corner_normals.push_back(mesh.positions[tri[k]].normalized());
    return mesh;
}

// A small camera (fast tests) with YCB-V's focal length scaled down.
inline Camera small_camera(int w = 160, int h = 120) {
    Camera cam;
    cam.width = w;
    cam.height = h;
    cam.K << 266.7, 0, 78.3, 0, 266.9, 60.2, 0, 0, 1;
    return cam;
}

// Analytic ray–sphere: the nearest positive t of org + t·dir, or −1.
inline double ray_sphere(const Vec3& org, const Vec3& dir, const Vec3& centre, double r) {
    const Vec3 oc = org - centre;
    const double a = dir.squaredNorm(), b = oc.dot(dir), c = oc.squaredNorm() - r * r;
    const double disc = b * b - a * c;
    if (disc < 0) return -1;
    const double sq = std::sqrt(disc);
    double t0 = (-b - sq) / a, t1 = (-b + sq) / a;
    return t0 > 0 ? t0 : (t1 > 0 ? t1 : -1);
}

}  // namespace ov9d::test
