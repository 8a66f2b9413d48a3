#include "ov9d/mesh/bop_ply.h"

#include <cstring>
#include <filesystem>
#include <map>
#include <unordered_map>

#include <Eigen/Geometry>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/mesh/texture_image.h"

namespace ov9d {

namespace {

// One PLY vertex: a position with the attributes of the corners that share it.
struct VertexKey {
    int position;
    float normal[3];
    float uv[2];

    bool operator==(const VertexKey& o) const { return std::memcmp(this, &o, sizeof o) == 0; }
};
static_assert(sizeof(VertexKey) == 24, "VertexKey must have no padding: it is hashed bytewise");

struct VertexKeyHash {
    std::size_t operator()(const VertexKey& k) const {
        std::uint32_t words[6];
        std::memcpy(words, &k, sizeof words);
        std::size_t h = 0;
        for (std::uint32_t w : words) h = (h ^ w) * 0x100000001B3ull;
        return h ^ (h >> 32);
    }
};

// Area-weighted vertex normals, for meshes that came without any: BOP's renderers shade with
// the PLY's normals.
std::vector<Eigen::Vector3f> smooth_normals(const Mesh& mesh) {
    std::vector<Eigen::Vector3d> sum(mesh.positions.size(), Eigen::Vector3d::Zero());
    for (const Eigen::Vector3i& t : mesh.triangles) {
        const Eigen::Vector3d a = mesh.positions[t[0]].cast<double>();
        const Eigen::Vector3d n = (mesh.positions[t[1]].cast<double>() - a)
                                      .cross(mesh.positions[t[2]].cast<double>() - a);
        for (int k = 0; k < 3; ++k) sum[t[k]] += n;
    }
    std::vector<Eigen::Vector3f> out(sum.size());
    for (std::size_t i = 0; i < sum.size(); ++i) {
        const double length = sum[i].norm();
        out[i] = length > 0 ? Eigen::Vector3f((sum[i] / length).cast<float>())
                            : Eigen::Vector3f::UnitZ();
    }
    return out;
}

// BOP models carry one texture. The one most triangles use wins; -1 if none loaded.
int choose_texture(const Mesh& mesh, const std::string& path) {
    std::map<int, std::size_t> uses;
    for (int m : mesh.triangle_materials) {
        const int t = mesh.materials[m].base_color_texture;
        if (t >= 0 && !mesh.textures[t].texels.empty()) ++uses[t];
    }
    int best = -1;
    std::size_t most = 0;
    for (auto [t, n] : uses)
        if (n > most) best = t, most = n;
    if (uses.size() > 1)
        warn(path, "the mesh has " + std::to_string(uses.size()) +
                       " base-colour textures and a BOP PLY holds one; writing '" +
                       mesh.textures[best].source + "'");
    return best;
}

template <typename T>
void append(std::string* out, T value) {
    static_assert(sizeof(T) == 1 || sizeof(T) == 4, "PLY fields used here are 1 or 4 bytes");
    // x86 and ARM Linux are little-endian, as is the format written.
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out->append(bytes, sizeof(T));
}

}  // namespace

void write_bop_ply(const Model& model, const std::string& path) {
    const Mesh& mesh = model.mesh;
    if (mesh.triangles.empty()) throw Error(path, "the model has no triangles to write");
    for (const Eigen::Vector3i& t : mesh.triangles)
        if (t.minCoeff() < 0 || t.maxCoeff() >= static_cast<int>(mesh.positions.size()))
            throw Error(path, "the model has a triangle index out of range");
    if (mesh.triangle_materials.size() != mesh.triangles.size())
        throw Error(path, "the model's triangle materials do not match its triangles");

    const bool uvs = mesh.has_uvs();
    const int texture = uvs ? choose_texture(mesh, path) : -1;
    const std::vector<Eigen::Vector3f> vertex_normals =
        mesh.has_normals() ? std::vector<Eigen::Vector3f>{} : smooth_normals(mesh);

    std::unordered_map<VertexKey, int, VertexKeyHash> index_of;
    std::vector<VertexKey> vertices;
    std::vector<Eigen::Vector3i> faces(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::size_t corner = 3 * t + k;
            VertexKey key{};
            key.position = mesh.triangles[t][k];
            const Eigen::Vector3f& n =
                mesh.has_normals() ? mesh.corner_normals[corner] : vertex_normals[key.position];
            for (int c = 0; c < 3; ++c) key.normal[c] = n[c] + 0.0f;  // -0 and +0 are one vertex
            if (uvs) {
                key.uv[0] = mesh.corner_uvs[corner].x() + 0.0f;
                // BOP's PLY texture coordinates follow OpenGL: v = 0 at the image's bottom row.
                key.uv[1] = 1.0f - mesh.corner_uvs[corner].y() + 0.0f;
            }
            auto [it, inserted] = index_of.try_emplace(key, static_cast<int>(vertices.size()));
            if (inserted) vertices.push_back(key);
            faces[t][k] = it->second;
        }
    }

    const std::filesystem::path ply(path);
    const std::string texture_name = ply.stem().string() + ".png";
    std::string header = "ply\nformat binary_little_endian 1.0\n";
    if (texture >= 0) header += "comment TextureFile " + texture_name + "\n";
    header += "element vertex " + std::to_string(vertices.size()) + "\n";
    header += "property float x\nproperty float y\nproperty float z\n";
    header += "property float nx\nproperty float ny\nproperty float nz\n";
    if (uvs) header += "property float texture_u\nproperty float texture_v\n";
    header += "element face " + std::to_string(faces.size()) + "\n";
    header += "property list uchar int vertex_indices\nend_header\n";

    std::string bytes = header;
    bytes.reserve(header.size() + vertices.size() * (uvs ? 32 : 24) + faces.size() * 13);
    for (const VertexKey& v : vertices) {
        const Eigen::Vector3f& p = mesh.positions[v.position];
        for (int c = 0; c < 3; ++c) append(&bytes, p[c]);
        for (int c = 0; c < 3; ++c) append(&bytes, v.normal[c]);
        if (uvs) append(&bytes, v.uv[0]), append(&bytes, v.uv[1]);
    }
    for (const Eigen::Vector3i& f : faces) {
        append(&bytes, std::uint8_t(3));
        for (int c = 0; c < 3; ++c) append(&bytes, std::int32_t(f[c]));
    }

    // The texture first: a PLY on disk never names a PNG that is not there yet.
    if (texture >= 0)
        write_texture_png(mesh.textures[texture], (ply.parent_path() / texture_name).string());
    write_file_atomic(path, bytes);
}

}  // namespace ov9d
