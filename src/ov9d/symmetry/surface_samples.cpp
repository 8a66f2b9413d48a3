#include "ov9d/symmetry/surface_samples.h"

#include <algorithm>
#include <cmath>

#include "ov9d/core/error.h"
#include "ov9d/core/rng.h"
#include "ov9d/mesh/texture_image.h"

namespace ov9d {
namespace {

double triangle_area(const Mesh& mesh, int t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Vec3 a = mesh.positions[tri[0]].cast<double>();
    const Vec3 b = mesh.positions[tri[1]].cast<double>();
    const Vec3 c = mesh.positions[tri[2]].cast<double>();
    return 0.5 * (b - a).cross(c - a).norm();
}

// A material's base colour as a viewer sees it: its linear factor encoded to sRGB by the
// 2.2 power law (close enough for comparing colours), times the texel if there is a texture.
Eigen::Vector3f surface_color(const Mesh& mesh, int t, const Eigen::Vector2f& uv) {
    const int m =
        t < static_cast<int>(mesh.triangle_materials.size()) ? mesh.triangle_materials[t] : 0;
    if (m < 0 || m >= static_cast<int>(mesh.materials.size())) return {0.8f, 0.8f, 0.8f};
    const Material& material = mesh.materials[m];
    Eigen::Vector3f color;
    for (int c = 0; c < 3; ++c)
        color[c] = std::pow(std::clamp(material.base_color_factor[c], 0.0f, 1.0f), 1.0f / 2.2f);
    const int tex = material.base_color_texture;
    if (tex >= 0 && tex < static_cast<int>(mesh.textures.size()) && mesh.has_uvs() &&
        !mesh.textures[tex].texels.empty()) {
        const std::array<std::uint8_t, 4> texel = texel_nearest(mesh.textures[tex], uv);
        for (int c = 0; c < 3; ++c) color[c] *= texel[c] / 255.0f;
    }
    return color;
}

}  // namespace

SurfaceSamples sample_surface(const Mesh& mesh, int count, std::uint64_t key) {
    const int triangles = static_cast<int>(mesh.triangles.size());
    std::vector<double> cumulative_area(triangles);
    double total = 0;
    for (int t = 0; t < triangles; ++t) cumulative_area[t] = total += triangle_area(mesh, t);
    if (!(total > 0)) throw Error(mesh.source, "has no surface area to sample");

    Rng rng(key);
    SurfaceSamples samples;
    samples.points_mm.reserve(count);
    samples.colors01.reserve(count);
    for (int i = 0; i < count; ++i) {
        const double pick = rng.uniform() * total;
        const int t = static_cast<int>(std::min<std::ptrdiff_t>(
            std::upper_bound(cumulative_area.begin(), cumulative_area.end(), pick) -
                cumulative_area.begin(),
            triangles - 1));
        // Uniform on the triangle: fold the unit square onto it.
        double u = rng.uniform();
        double v = rng.uniform();
        if (u + v > 1) {
            u = 1 - u;
            v = 1 - v;
        }
        const Eigen::Vector3i& tri = mesh.triangles[t];
        const float w0 = static_cast<float>(1 - u - v), w1 = static_cast<float>(u),
                    w2 = static_cast<float>(v);
        samples.points_mm.push_back(w0 * mesh.positions[tri[0]] + w1 * mesh.positions[tri[1]] +
                                    w2 * mesh.positions[tri[2]]);
        Eigen::Vector2f uv = Eigen::Vector2f::Zero();
        if (mesh.has_uvs())
            uv = w0 * mesh.corner_uvs[3 * t] + w1 * mesh.corner_uvs[3 * t + 1] +
                 w2 * mesh.corner_uvs[3 * t + 2];
        samples.colors01.push_back(surface_color(mesh, t, uv));
    }
    return samples;
}

SurfaceMoments surface_moments(const Mesh& mesh) {
    // Per triangle with corners a, b, c and area A: ∫x dA = A (a + b + c) / 3 and
    // ∫x xᵀ dA = A / 12 (a aᵀ + b bᵀ + c cᵀ + s sᵀ) with s = a + b + c.
    SurfaceMoments m;
    Vec3 first = Vec3::Zero();
    Mat3 second = Mat3::Zero();
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
        const Eigen::Vector3i& tri = mesh.triangles[t];
        const Vec3 a = mesh.positions[tri[0]].cast<double>();
        const Vec3 b = mesh.positions[tri[1]].cast<double>();
        const Vec3 c = mesh.positions[tri[2]].cast<double>();
        const double area = 0.5 * (b - a).cross(c - a).norm();
        const Vec3 s = a + b + c;
        m.area_mm2 += area;
        first += area / 3 * s;
        second += area / 12 *
                  (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
    if (!(m.area_mm2 > 0)) throw Error(mesh.source, "has no surface area");
    m.centroid_mm = first / m.area_mm2;
    m.covariance_mm2 = second / m.area_mm2 - m.centroid_mm * m.centroid_mm.transpose();
    return m;
}

}  // namespace ov9d
