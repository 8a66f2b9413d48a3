#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/mesh/importers.h"
#include "ov9d/mesh/mesh_builder.h"
#include "ov9d/mesh/texture_image.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

// Some assimp readers repair bad input (an OFF face index past the vertex list is clamped) and
// only say so in the log, so the log of each import is collected for that import's thread.
thread_local std::vector<std::string>* t_assimp_messages = nullptr;

class CollectingStream : public Assimp::LogStream {
  public:
    void write(const char* message) override {
        if (t_assimp_messages == nullptr || message == nullptr) return;
        std::string text = message;
        // "Warn,  T0: OFF: ..." -> "OFF: ..."
        for (const char* severity : {"Info,", "Warn,", "Error,", "Debug,"})
            if (text.rfind(severity, 0) == 0) {
                const std::size_t colon = text.find(": ");
                if (colon != std::string::npos) text = text.substr(colon + 2);
                break;
            }
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
        t_assimp_messages->push_back(text);
    }
};

void install_assimp_log_stream() {
    static std::once_flag once;
    std::call_once(once, [] {
        if (Assimp::DefaultLogger::isNullLogger())
            Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0u);
        Assimp::DefaultLogger::get()->attachStream(new CollectingStream,
                                                   Assimp::Logger::Warn | Assimp::Logger::Err);
    });
}

class MessageCapture {
  public:
    MessageCapture() { t_assimp_messages = &messages; }
    ~MessageCapture() { t_assimp_messages = nullptr; }
    std::vector<std::string> messages;
};

bool contains(const std::string& text, const char* what) {
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return lower.find(what) != std::string::npos;
}

// Validation remarks about what ov9d drops or ignores anyway (unreferenced vertices, MTL
// opacity) would only be noise in a dataset build's log.
bool harmless(const std::string& message) {
    return contains(message, "unreferenced vertices") || contains(message, "opacity");
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
    Eigen::Matrix4d e;
    e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
        m.d4;
    return e;
}

std::string texture_name(const aiString& s) {
    std::string name(s.C_Str());
    std::replace(name.begin(), name.end(), '\\', '/');  // MTL files written on Windows
    if (name.rfind("file://", 0) == 0) name = name.substr(7);
    return name;
}

// Loads each texture once per mesh file, keyed by the name the material gives.
class TextureTable {
  public:
    TextureTable(const aiScene* scene, const std::string& mesh_path, Mesh* mesh)
        : scene_(scene), mesh_path_(mesh_path), mesh_(mesh) {}

    int get(const aiString& raw) {
        const std::string name = texture_name(raw);
        if (name.empty()) return -1;
        auto found = index_.find(name);
        if (found != index_.end()) return found->second;
        const int index = load(raw, name);
        index_.emplace(name, index);
        return index;
    }

  private:
    int load(const aiString& raw, const std::string& name) {
        std::optional<Texture> texture;
        std::string why;
        std::string shown = name;
        if (const aiTexture* embedded = scene_->GetEmbeddedTexture(raw.C_Str())) {
            shown = mesh_path_ + "#" + name;
            texture = decode_embedded(*embedded, shown, &why);
        } else {
            const std::string path = resolve(name);
            shown = path;
            texture = read_texture_file(path, &why);
        }
        if (!texture) {
            warn(mesh_path_, "texture '" + shown + "': " + why + "; rendering untextured");
            return -1;
        }
        mesh_->textures.push_back(std::move(*texture));
        return static_cast<int>(mesh_->textures.size()) - 1;
    }

    static std::optional<Texture> decode_embedded(const aiTexture& t, const std::string& source,
                                                  std::string* why) {
        if (t.mHeight == 0)  // compressed file bytes, mWidth of them
            return read_texture_memory(t.pcData, t.mWidth, source, why);
        Texture texture;
        texture.source = source;
        texture.width = static_cast<int>(t.mWidth);
        texture.height = static_cast<int>(t.mHeight);
        texture.channels = 4;
        texture.texels.reserve(std::size_t(t.mWidth) * t.mHeight * 4);
        for (std::size_t i = 0; i < std::size_t(t.mWidth) * t.mHeight; ++i) {
            const aiTexel& p = t.pcData[i];
            texture.texels.insert(texture.texels.end(), {p.r, p.g, p.b, p.a});
        }
        return texture;
    }

    // Relative to the mesh file; failing that, the bare file name beside it (exporters often
    // write the absolute path of the machine they ran on).
    std::string resolve(const std::string& name) const {
        const fs::path dir = fs::path(mesh_path_).parent_path();
        const fs::path given(name);
        std::error_code ec;
        if (given.is_absolute() && fs::is_regular_file(given, ec)) return given.string();
        const fs::path beside = dir / given.relative_path();
        if (fs::is_regular_file(beside, ec)) return beside.string();
        const fs::path by_name = dir / given.filename();
        if (fs::is_regular_file(by_name, ec)) return by_name.string();
        return given.is_absolute() ? given.string() : beside.string();
    }

    const aiScene* scene_;
    const std::string& mesh_path_;
    Mesh* mesh_;
    std::map<std::string, int> index_;
};

int first_texture(const aiMaterial& m, std::initializer_list<aiTextureType> types,
                  TextureTable* table, unsigned* uv_channel) {
    for (aiTextureType type : types) {
        aiString name;
        if (m.GetTexture(type, 0, &name) != AI_SUCCESS) continue;
        if (uv_channel) {
            int channel = 0;
            if (m.Get(AI_MATKEY_UVWSRC(type, 0), channel) == AI_SUCCESS && channel >= 0)
                *uv_channel = static_cast<unsigned>(channel);
        }
        return table->get(name);
    }
    return -1;
}

// MTL's Kd/Ks/Ns/Ke and assimp's PBR keys onto Material. The MTL opacity (d, Tr) is ignored:
// exporters disagree on what Tr means (MeshLab writes `Tr 1` on opaque scans).
Material convert_material(const aiMaterial& m, TextureTable* table, unsigned* uv_channel) {
    Material out;
    aiString name;
    if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
    aiColor4D base;
    aiColor3D c;
    if (m.Get(AI_MATKEY_BASE_COLOR, base) == AI_SUCCESS)
        out.base_color_factor = {base.r, base.g, base.b, 1.0f};
    else if (m.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
        out.base_color_factor = {c.r, c.g, c.b, 1.0f};
    if (m.Get(AI_MATKEY_COLOR_SPECULAR, c) == AI_SUCCESS) out.specular = {c.r, c.g, c.b};
    if (m.Get(AI_MATKEY_COLOR_EMISSIVE, c) == AI_SUCCESS) out.emission = {c.r, c.g, c.b};
    float f;
    if (m.Get(AI_MATKEY_SHININESS, f) == AI_SUCCESS) out.shininess = f;
    if (m.Get(AI_MATKEY_METALLIC_FACTOR, f) == AI_SUCCESS) out.metallic = f;
    if (m.Get(AI_MATKEY_ROUGHNESS_FACTOR, f) == AI_SUCCESS) out.roughness = f;
    if (!out.base_color_factor.allFinite()) out.base_color_factor.setOnes();
    if (!out.specular.allFinite()) out.specular.setZero();
    if (!out.emission.allFinite()) out.emission.setZero();

    out.base_color_texture =
        first_texture(m, {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}, table, uv_channel);
    out.normal_texture = first_texture(m, {aiTextureType_NORMALS}, table, nullptr);
    return out;
}

void add_mesh(const aiMesh& in, const Eigen::Matrix4d& world_from_mesh, unsigned uv_channel,
              MeshBuilder* builder, const std::string& path) {
    if ((in.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0 || in.mVertices == nullptr) return;
    const Eigen::Matrix3d linear = world_from_mesh.topLeftCorner<3, 3>();
    const Eigen::Vector3d offset = world_from_mesh.topRightCorner<3, 1>();
    const Eigen::Matrix3d normal_matrix = linear.inverse().transpose();
    // A mirroring transform turns the winding around; swap two corners to keep faces outward.
    const bool mirrored = linear.determinant() < 0;

    // Positions are added as triangles use them: unreferenced vertices (scans have them) would
    // count in the bounding box but not appear in the written model.
    std::vector<int> position_index(in.mNumVertices, -1);
    auto position_of = [&](unsigned v) {
        if (position_index[v] < 0) {
            const aiVector3D& p = in.mVertices[v];
            const Eigen::Vector3d world = linear * Eigen::Vector3d(p.x, p.y, p.z) + offset;
            position_index[v] = builder->add_position(world.cast<float>());
        }
        return position_index[v];
    };
    if (uv_channel >= AI_MAX_NUMBER_OF_TEXTURECOORDS || !in.HasTextureCoords(uv_channel))
        uv_channel = 0;
    const bool has_uvs = in.HasTextureCoords(uv_channel);
    const bool has_normals = in.HasNormals();

    for (unsigned f = 0; f < in.mNumFaces; ++f) {
        const aiFace& face = in.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines: nothing to render
        unsigned idx[3] = {face.mIndices[0], face.mIndices[1], face.mIndices[2]};
        if (mirrored) std::swap(idx[1], idx[2]);
        Eigen::Vector3i tri;
        Eigen::Vector3f normals[3];
        Eigen::Vector2f uvs[3];
        for (int k = 0; k < 3; ++k) {
            if (idx[k] >= in.mNumVertices)
                throw Error(path, "a face uses vertex " + std::to_string(idx[k]) + " of " +
                                      std::to_string(in.mNumVertices));
            tri[k] = position_of(idx[k]);
            if (has_normals) {
                const aiVector3D& n = in.mNormals[idx[k]];
                Eigen::Vector3d world = normal_matrix * Eigen::Vector3d(n.x, n.y, n.z);
                normals[k] = world.cast<float>();
            }
            if (has_uvs) {
                const aiVector3D& t = in.mTextureCoords[uv_channel][idx[k]];
                // assimp keeps OpenGL's origin (v = 0 at the bottom row); Mesh wants glTF's.
                uvs[k] = {t.x, 1.0f - t.y};
            }
        }
        builder->add_triangle(tri, static_cast<int>(in.mMaterialIndex),
                              has_normals ? normals : nullptr, has_uvs ? uvs : nullptr);
    }
}

}  // namespace

bool assimp_reads_extension(const std::string& extension) {
    if (extension.size() < 2 || extension[0] != '.') return false;
    Assimp::Importer importer;
    return importer.IsExtensionSupported(extension);
}

Mesh import_with_assimp(const std::string& path) {
    install_assimp_log_stream();
    MessageCapture capture;
    Assimp::Importer importer;
    // Node transforms are applied by the walk below, not by aiProcess_PreTransformVertices, so
    // that a mirroring node keeps outward faces and a mesh without nodes counts as no triangles.
    // No aiProcess_JoinIdenticalVertices: it merges a NaN vertex into a neighbour (NaN compares
    // false), hiding it; MeshBuilder welds exact duplicates instead. No normal generation
    // either: a mesh without normals keeps none, and the renderer shades it flat.
    const unsigned flags =
        aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (scene == nullptr) {
        const std::string message = importer.GetErrorString();
        if (contains(message, "no faces") || contains(message, "orphaned"))
            throw Error(path,
                        "has no triangles (a point cloud, or only lines?); assimp: " + message);
        if (contains(message, "bad_alloc"))
            throw Error(path, "assimp ran out of memory reading it (a corrupt element count?)");
        throw Error(path, "assimp could not read it: " + message);
    }
    for (const std::string& message : capture.messages)
        if (contains(message, "out of range")) throw Error(path, "assimp: " + message);

    Mesh collected;
    TextureTable textures(scene, path, &collected);
    std::vector<unsigned> uv_channels(scene->mNumMaterials, 0);
    for (unsigned m = 0; m < scene->mNumMaterials; ++m)
        collected.materials.push_back(
            convert_material(*scene->mMaterials[m], &textures, &uv_channels[m]));
    if (collected.materials.empty()) collected.materials.push_back(Material{"default"});

    MeshBuilder builder(path);
    builder.mesh().materials = std::move(collected.materials);
    builder.mesh().textures = std::move(collected.textures);

    // Depth-first over the node tree, world_from_node composed on the way down.
    std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack;
    if (scene->mRootNode) stack.emplace_back(scene->mRootNode, Eigen::Matrix4d::Identity());
    while (!stack.empty()) {
        auto [node, parent] = stack.back();
        stack.pop_back();
        const Eigen::Matrix4d world_from_node = parent * to_eigen(node->mTransformation);
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            const unsigned m = node->mMeshes[i];
            if (m >= scene->mNumMeshes) throw Error(path, "a node names a mesh that is missing");
            const aiMesh& mesh = *scene->mMeshes[m];
            if (mesh.mMaterialIndex >= builder.mesh().materials.size())
                throw Error(path, "a mesh names a material that is missing");
            add_mesh(mesh, world_from_node, uv_channels[mesh.mMaterialIndex], &builder, path);
        }
        for (unsigned c = node->mNumChildren; c-- > 0;)
            stack.emplace_back(node->mChildren[c], world_from_node);
    }
    // Repeats (one per bad face) would drown the rest of the log.
    std::vector<std::string> shown;
    for (const std::string& message : capture.messages) {
        if (std::find(shown.begin(), shown.end(), message) != shown.end()) continue;
        if (harmless(message)) continue;
        if (shown.size() == 5) {
            warn(path, "assimp: more warnings not shown");
            break;
        }
        shown.push_back(message);
        warn(path, "assimp: " + message);
    }
    return builder.finish();
}

}  // namespace ov9d
