// Meshes for the physics tests: the repository's test meshes at a chosen scale, a box, and
// points on a mesh's surface.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "ov9d/core/rng.h"
#include "ov9d/mesh/load_mesh.h"

namespace ov9d::test {

inline std::string physics_mesh(const std::string& name) {
    return std::string(OV9D_TEST_DATA) + "/meshes/" + name;
}

inline Model load_scaled(const std::string& file, double mm_per_unit) {
    return load_model(physics_mesh(file), UnitRequest{mm_per_unit, "--scale-to-mm"});
}

// A closed box [−size/2, size/2], 12 triangles.
inline Mesh box_mesh(const Vec3& size, const std::string& name = "box") {
    Mesh mesh;
    mesh.source = name;
    for (int i = 0; i < 8; ++i)
        mesh.positions.emplace_back(float((i & 1 ? 0.5 : -0.5) * size.x()),
                                    float((i & 2 ? 0.5 : -0.5) * size.y()),
                                    float((i & 4 ? 0.5 : -0.5) * size.z()));
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        mesh.triangles.emplace_back(q[0], q[1], q[2]);
        mesh.triangles.emplace_back(q[0], q[2], q[3]);
    }
    mesh.triangle_materials.assign(mesh.triangles.size(), 0);
    mesh.materials.resize(1);
    return mesh;
}

// Points on the mesh's surface, triangle-area-weighted, seeded (model frame).
inline std::vector<Vec3> surface_samples(const Mesh& mesh, int count, std::uint64_t seed) {
    std::vector<double> cumulative;
    double total = 0;
    for (const Eigen::Vector3i& t : mesh.triangles) {
        const Vec3 a = mesh.positions[t[0]].cast<double>(), b = mesh.positions[t[1]].cast<double>(),
                   c = mesh.positions[t[2]].cast<double>();
        total += 0.5 * (b - a).cross(c - a).norm();
        cumulative.push_back(total);
    }
    Rng rng(seed);
    std::vector<Vec3> out;
    for (int i = 0; i < count; ++i) {
        const double pick = rng.uniform() * total;
        const int t =
            int(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
        const Eigen::Vector3i& tri = mesh.triangles[std::min(t, int(mesh.triangles.size()) - 1)];
        double u = rng.uniform(), v = rng.uniform();
        if (u + v > 1) u = 1 - u, v = 1 - v;
        const Vec3 a = mesh.positions[tri[0]].cast<double>();
        out.push_back(a + u * (mesh.positions[tri[1]].cast<double>() - a) +
                      v * (mesh.positions[tri[2]].cast<double>() - a));
    }
    return out;
}

inline std::vector<Vec3> vertices_of(const Mesh& mesh) {
    std::vector<Vec3> out;
    for (const Eigen::Vector3f& p : mesh.positions) out.push_back(p.cast<double>());
    return out;
}

}  // namespace ov9d::test
