#include "procedural_meshes.h"

#include <cmath>
#include <map>
#include <tuple>

#include "ov9d/core/rng.h"

namespace ov9d::symmetry_test {
namespace {

// Welds by position rounded to 1e-4 mm, so subdivided edges share their points.
class MeshBuilder {
  public:
    int vertex(const Eigen::Vector3f& p) {
        const auto key = std::make_tuple(std::lround(p.x() * 1e4), std::lround(p.y() * 1e4),
                                         std::lround(p.z() * 1e4));
        auto [it, inserted] = index_.emplace(key, static_cast<int>(mesh_.positions.size()));
        if (inserted) mesh_.positions.push_back(p);
        return it->second;
    }
    void triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
        mesh_.triangles.emplace_back(vertex(a), vertex(b), vertex(c));
        mesh_.triangle_materials.push_back(0);
    }
    Mesh finish(const std::string& source) {
        mesh_.source = source;
        mesh_.materials.push_back(Material{});
        return std::move(mesh_);
    }

  private:
    Mesh mesh_;
    std::map<std::tuple<long, long, long>, int> index_;
};

Eigen::Vector3f f(double x, double y, double z) {
    return Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

Eigen::Vector3f polygon_corner(int i, int n, double radius, double z) {
    const double phi = 2 * M_PI * i / n;
    return f(radius * std::cos(phi), radius * std::sin(phi), z);
}

}  // namespace

Mesh subdivided(const Mesh& mesh, int k) {
    MeshBuilder b;
    for (const Eigen::Vector3i& t : mesh.triangles) {
        const Eigen::Vector3f A = mesh.positions[t[0]], B = mesh.positions[t[1]],
                              C = mesh.positions[t[2]];
        auto at = [&](int i, int j) {  // i steps towards B, j towards C
            return Eigen::Vector3f(A + (B - A) * (float(i) / k) + (C - A) * (float(j) / k));
        };
        for (int i = 0; i < k; ++i)
            for (int j = 0; i + j < k; ++j) {
                b.triangle(at(i, j), at(i + 1, j), at(i, j + 1));
                if (i + j + 1 < k) b.triangle(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            }
    }
    return b.finish(mesh.source);
}

Mesh prism(int n, double radius_mm, double height_mm) {
    MeshBuilder b;
    const double h = height_mm / 2;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3f a0 = polygon_corner(i, n, radius_mm, -h);
        const Eigen::Vector3f a1 = polygon_corner(i + 1, n, radius_mm, -h);
        const Eigen::Vector3f b0 = polygon_corner(i, n, radius_mm, h);
        const Eigen::Vector3f b1 = polygon_corner(i + 1, n, radius_mm, h);
        b.triangle(a0, a1, b1);
        b.triangle(a0, b1, b0);
        b.triangle(f(0, 0, h), b0, b1);
        b.triangle(f(0, 0, -h), a1, a0);
    }
    return subdivided(b.finish("prism " + std::to_string(n)), 6);
}

Mesh pyramid(int n, double radius_mm, double height_mm) {
    MeshBuilder b;
    const double h = height_mm / 2;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3f a0 = polygon_corner(i, n, radius_mm, -h);
        const Eigen::Vector3f a1 = polygon_corner(i + 1, n, radius_mm, -h);
        b.triangle(a0, a1, f(0, 0, h));
        b.triangle(f(0, 0, -h), a1, a0);
    }
    return subdivided(b.finish("pyramid " + std::to_string(n)), 8);
}

Mesh box(const Vec3& size_mm) {
    MeshBuilder b;
    const Vec3 h = size_mm / 2;
    auto corner = [&](int i) {
        return f((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    };
    // Each face as two triangles, outward.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : faces) {
        b.triangle(corner(q[0]), corner(q[1]), corner(q[2]));
        b.triangle(corner(q[0]), corner(q[2]), corner(q[3]));
    }
    return subdivided(b.finish("box"), 8);
}

Mesh sphere(double radius_mm, int level) {
    const double g = (1 + std::sqrt(5.0)) / 2;
    const Eigen::Vector3f v[12] = {f(-1, g, 0), f(1, g, 0), f(-1, -g, 0), f(1, -g, 0),
                                   f(0, -1, g), f(0, 1, g), f(0, -1, -g), f(0, 1, -g),
                                   f(g, 0, -1), f(g, 0, 1), f(-g, 0, -1), f(-g, 0, 1)};
    const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                              {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                              {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                              {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    MeshBuilder b;
    for (const auto& t : faces) b.triangle(v[t[0]], v[t[1]], v[t[2]]);
    Mesh m = subdivided(b.finish("sphere"), 1 << level);
    for (Eigen::Vector3f& p : m.positions) p = p.normalized() * static_cast<float>(radius_mm);
    return m;
}

Mesh rotated(const Mesh& mesh, const Mat3& R) {
    Mesh m = mesh;
    const Eigen::Matrix3f Rf = R.cast<float>();
    for (Eigen::Vector3f& p : m.positions) p = Rf * p;
    return m;
}

Mesh noisy(const Mesh& mesh, double rms_fraction, double diameter_mm, std::uint64_t key) {
    Mesh m = mesh;
    Rng rng(key);
    const double sigma = rms_fraction * diameter_mm / std::sqrt(3.0);
    for (Eigen::Vector3f& p : m.positions)
        for (int c = 0; c < 3; ++c) p[c] += static_cast<float>(sigma * rng.normal());
    return m;
}

Mat3 random_rotation(std::uint64_t key) {
    Rng rng(key);
    // A uniform unit quaternion from four normals.
    double q[4];
    for (double& c : q) c = rng.normal();
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

}  // namespace ov9d::symmetry_test
