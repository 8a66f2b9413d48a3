// Assembles a Mesh from an importer's triangles: welds exactly coincident positions, keeps
// per-corner attributes, and rejects non-finite geometry. Shared by the assimp and glTF paths.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "ov9d/mesh/mesh.h"

namespace ov9d {

class MeshBuilder {
  public:
    explicit MeshBuilder(std::string source);

    // The index of `p` in the mesh, welded with an identical earlier position. Throws
    // ov9d::Error on NaN or infinite coordinates.
    int add_position(const Eigen::Vector3f& p);

    // `normals` and `uvs` point at three corner values or are null. `material` indexes
    // Mesh::materials.
    void add_triangle(const Eigen::Vector3i& corners, int material, const Eigen::Vector3f* normals,
                      const Eigen::Vector2f* uvs);

    Mesh& mesh() { return mesh_; }
    std::size_t triangle_count() const { return mesh_.triangles.size(); }

    // Fills attributes some triangles lacked (geometric normal, uv 0) so that each corner array
    // is either empty or complete, then hands the mesh over.
    Mesh finish();

  private:
    struct PositionHash {
        std::size_t operator()(const Eigen::Vector3f& p) const;
    };
    struct PositionEqual {
        bool operator()(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const { return a == b; }
    };

    Mesh mesh_;
    std::unordered_map<Eigen::Vector3f, int, PositionHash, PositionEqual> index_of_;
    std::vector<Eigen::Vector3f> normals_;  // per corner, zero where missing
    std::vector<Eigen::Vector2f> uvs_;
    std::vector<bool> triangle_has_normal_;  // per triangle
    std::vector<bool> triangle_has_uv_;
    bool any_normals_ = false;
    bool any_uvs_ = false;
};

// Throws ov9d::Error naming the mesh if it has no triangles, indices out of range, attribute
// arrays of the wrong length or non-finite positions.
void check_mesh(const Mesh& mesh);

}  // namespace ov9d
