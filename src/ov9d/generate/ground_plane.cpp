#include "ov9d/generate/ground_plane.h"

#include <array>

#include "ov9d/scene/look_at.h"

namespace ov9d {

Mesh ground_plane(const ObjectInfo& info, const Vec3& up, const Vec3& albedo) {
    const Vec3 half = info.bbox_size_mm / 2;
    const double below = half.cwiseProduct(up.cwiseAbs()).sum();
    const RigidTransform basis = cam_from_world_look_at(Vec3::Zero(), -up, up.unitOrthogonal());
    const Vec3 x = basis.R.row(0).transpose(), y = basis.R.row(1).transpose();
    const double s = 10 * info.diagonal_mm();
    const Vec3 c = -below * up;
    Mesh mesh;
    mesh.source = "ground plane";
    const std::array<Vec3, 4> corners = {c - s * x - s * y, c + s * x - s * y, c + s * x + s * y,
                                         c - s * x + s * y};
    for (const Vec3& p : corners) mesh.positions.push_back(p.cast<float>());
    // Wound so the geometric normal is +up (the renderer shades both sides anyway).
    mesh.triangles = {{0, 2, 1}, {0, 3, 2}};
    if ((x.cross(y)).dot(up) < 0) mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.triangle_materials = {0, 0};
    Material m;
    m.name = "ground";
    m.base_color_factor =
        Eigen::Vector4f(float(albedo.x()), float(albedo.y()), float(albedo.z()), 1);
    m.specular_weight = 0;
    mesh.materials = {m};
    return mesh;
}

}  // namespace ov9d
