#include "ov9d/mesh/mesh_builder.h"

#include <cmath>
#include <cstring>

#include <Eigen/Geometry>

#include "ov9d/core/error.h"

namespace ov9d {

std::size_t MeshBuilder::PositionHash::operator()(const Eigen::Vector3f& p) const {
    std::size_t h = 0;
    for (int i = 0; i < 3; ++i) {
        // + 0.0f turns -0 into +0, which compare equal and so must hash equal.
        const float c = p[i] + 0.0f;
        std::uint32_t bits;
        std::memcpy(&bits, &c, sizeof bits);
        h = h * 0x9E3779B97F4A7C15ull + bits;
    }
    return h ^ (h >> 29);
}

MeshBuilder::MeshBuilder(std::string source) {
    mesh_.source = std::move(source);
}

int MeshBuilder::add_position(const Eigen::Vector3f& p) {
    if (!p.allFinite())
        throw Error(mesh_.source, "vertex " + std::to_string(mesh_.positions.size()) +
                                      " has a NaN or infinite coordinate");
    auto [it, inserted] = index_of_.try_emplace(p, static_cast<int>(mesh_.positions.size()));
    if (inserted) mesh_.positions.push_back(p);
    return it->second;
}

void MeshBuilder::add_triangle(const Eigen::Vector3i& corners, int material,
                               const Eigen::Vector3f* normals, const Eigen::Vector2f* uvs) {
    mesh_.triangles.push_back(corners);
    mesh_.triangle_materials.push_back(material);
    for (int k = 0; k < 3; ++k) {
        // A non-finite normal or uv is an exporter's glitch, not a reason to drop the mesh.
        Eigen::Vector3f n = normals ? normals[k] : Eigen::Vector3f::Zero();
        Eigen::Vector2f uv = uvs ? uvs[k] : Eigen::Vector2f::Zero();
        if (!n.allFinite()) n.setZero();
        if (!uv.allFinite()) uv.setZero();
        normals_.push_back(n);
        uvs_.push_back(uv);
    }
    triangle_has_normal_.push_back(normals != nullptr);
    triangle_has_uv_.push_back(uvs != nullptr);
    any_normals_ |= normals != nullptr;
    any_uvs_ |= uvs != nullptr;
}

Mesh MeshBuilder::finish() {
    const std::size_t n = mesh_.triangles.size();
    if (any_normals_) {
        for (std::size_t t = 0; t < n; ++t) {
            const Eigen::Vector3i& tri = mesh_.triangles[t];
            Eigen::Vector3f face = (mesh_.positions[tri[1]] - mesh_.positions[tri[0]])
                                       .cross(mesh_.positions[tri[2]] - mesh_.positions[tri[0]]);
            const float length = face.norm();
            face = length > 0 ? Eigen::Vector3f(face / length) : Eigen::Vector3f::Zero();
            for (int k = 0; k < 3; ++k) {
                Eigen::Vector3f& c = normals_[3 * t + k];
                if (!triangle_has_normal_[t]) c = face;
                // Zero-length normals exist in real files; the face normal is the honest stand-in.
                const float cn = c.norm();
                c = cn > 0 ? Eigen::Vector3f(c / cn) : face;
            }
        }
        mesh_.corner_normals = std::move(normals_);
    }
    if (any_uvs_) mesh_.corner_uvs = std::move(uvs_);
    if (mesh_.materials.empty()) mesh_.materials.push_back(Material{"default"});
    index_of_.clear();
    return std::move(mesh_);
}

void check_mesh(const Mesh& mesh) {
    if (mesh.triangles.empty())
        throw Error(mesh.source, "has no triangles (a point cloud, or only lines or points?)");
    const int n = static_cast<int>(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        if (!mesh.positions[i].allFinite())
            throw Error(mesh.source,
                        "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (mesh.triangles[t][k] < 0 || mesh.triangles[t][k] >= n)
                throw Error(mesh.source, "triangle " + std::to_string(t) + " uses vertex " +
                                             std::to_string(mesh.triangles[t][k]) + " of " +
                                             std::to_string(n));
    const std::size_t corners = 3 * mesh.triangles.size();
    if (!mesh.corner_uvs.empty() && mesh.corner_uvs.size() != corners)
        throw Error(mesh.source, "has " + std::to_string(mesh.corner_uvs.size()) +
                                     " corner uvs for " + std::to_string(corners) + " corners");
    if (!mesh.corner_normals.empty() && mesh.corner_normals.size() != corners)
        throw Error(mesh.source, "has " + std::to_string(mesh.corner_normals.size()) +
                                     " corner normals for " + std::to_string(corners) + " corners");
    if (mesh.triangle_materials.size() != mesh.triangles.size())
        throw Error(mesh.source, "has " + std::to_string(mesh.triangle_materials.size()) +
                                     " triangle materials for " +
                                     std::to_string(mesh.triangles.size()) + " triangles");
    const int materials = static_cast<int>(mesh.materials.size());
    for (int m : mesh.triangle_materials)
        if (m < 0 || m >= materials)
            throw Error(mesh.source, "a triangle uses material " + std::to_string(m) + " of " +
                                         std::to_string(materials));
    const int textures = static_cast<int>(mesh.textures.size());
    for (const Material& m : mesh.materials)
        for (int t : {m.base_color_texture, m.metallic_roughness_texture, m.normal_texture})
            if (t < -1 || t >= textures)
                throw Error(mesh.source, "material '" + m.name + "' uses texture " +
                                             std::to_string(t) + " of " + std::to_string(textures));
}

}  // namespace ov9d
