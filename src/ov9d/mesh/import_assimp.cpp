#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <system_error>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <assimp/commonMetaData.h>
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
#include "ov9d/mesh/mesh_unit.h"
#include "ov9d/mesh/texture_image.h"
#include "ov9d/mesh/xml_root_attribute.h"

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

const aiMetadataEntry* metadata_entry(const aiMetadata* metadata, const char* key) {
    if (metadata == nullptr || metadata->mKeys == nullptr || metadata->mValues == nullptr)
        return nullptr;
    for (unsigned i = 0; i < metadata->mNumProperties; ++i)
        if (std::strcmp(metadata->mKeys[i].C_Str(), key) == 0)
            return metadata->mValues[i].mData ? &metadata->mValues[i] : nullptr;
    return nullptr;
}

// assimp 5.2's FBX reader stores UnitScaleFactor as a float; later versions may use a double.
std::optional<double> metadata_number(const aiMetadata* metadata, const char* key) {
    const aiMetadataEntry* e = metadata_entry(metadata, key);
    if (e == nullptr) return std::nullopt;
    switch (e->mType) {
        case AI_FLOAT:
            return *static_cast<const float*>(e->mData);
        case AI_DOUBLE:
            return *static_cast<const double*>(e->mData);
        case AI_INT32:
            return *static_cast<const std::int32_t*>(e->mData);
        default:
            return std::nullopt;
    }
}

std::string metadata_string(const aiMetadata* metadata, const char* key) {
    const aiMetadataEntry* e = metadata_entry(metadata, key);
    if (e == nullptr || e->mType != AI_AISTRING) return "";
    return static_cast<const aiString*>(e->mData)->C_Str();
}

// A value from the file, made safe to put in a one-line message.
std::string printable(const std::string& value) {
    std::string out;
    for (unsigned char c : value.substr(0, 40)) out += c < 0x20 || c == 0x7f ? '?' : char(c);
    return value.size() > 40 ? out + "..." : out;
}

std::string upper_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::toupper(c)); });
    return ext;
}

// AMF's <amf unit="...">, which assimp checks and then drops. The spec's default is millimetres.
MeshUnit amf_unit(const std::string& path) {
    // The root's start tag comes before any geometry; a MiB leaves room for a long prolog.
    const XmlRootAttribute unit =
        read_xml_root_attribute(read_file_head(path, std::size_t(1) << 20), "amf", "unit");
    if (!unit.root_found) return {0, "AMF: no <amf> start tag found to read its unit from"};
    if (!unit.value) return {1.0, "AMF without a unit attribute: millimetres by specification"};
    std::string name = *unit.value;
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    static const std::map<std::string, double> kMmPerUnit = {
        {"millimeter", 1.0}, {"millimeters", 1.0}, {"meter", 1000.0},
        {"inch", 25.4},      {"feet", 304.8},      {"micron", 0.001}};
    const auto found = kMmPerUnit.find(name);
    const std::string quoted = "unit=\"" + printable(*unit.value) + "\"";
    if (found == kMmPerUnit.end()) return {0, "AMF " + quoted + " is not a unit ov9d knows"};
    return {found->second, "AMF " + quoted};
}

// What the file declares for its coordinates, and the uniform scale assimp has already put on
// the root node for it. assimp 5.2's COLLADA reader multiplies the root by <unit meter> (turning
// the scene into metres, with no option to stop it); the walk divides that back out so that
// positions stay the file's own numbers, and an explicit unit applies to those.
struct DeclaredUnit {
    MeshUnit unit;
    double applied_scale = 1.0;
};

DeclaredUnit declared_unit(const aiScene& scene, const std::string& path) {
    const std::string format = metadata_string(scene.mMetaData, AI_METADATA_SOURCE_FORMAT);
    const std::string ext = upper_extension(path);
    DeclaredUnit out;
    if (contains(format, "collada")) {
        // The root is the visual scene, which has no transform of its own: what it holds is the
        // unit's scale times, for a Z_UP or X_UP file, a rotation (determinant 1).
        const double s = scene.mRootNode ? std::cbrt(to_eigen(scene.mRootNode->mTransformation)
                                                         .topLeftCorner<3, 3>()
                                                         .determinant())
                                         : 1.0;
        if (std::isfinite(s) && s != 0) out.applied_scale = s;
        const double metres = round_to_float_digits(s);
        if (!(std::isfinite(s) && s > 0))
            out.unit.source = "COLLADA <unit meter=\"" + format_scale(metres) +
                              "\"> is not a positive scale; ignored";
        else if (metres == 1.0)
            out.unit = {1000.0, "COLLADA: metres (<unit meter=\"1\"> or no <unit>)"};
        else
            out.unit = {round_to_float_digits(1000.0 * s),
                        "COLLADA <unit meter=\"" + format_scale(metres) + "\">"};
    } else if (contains(format, "fbx")) {
        // FBX's GlobalSettings: centimetres per unit (the FBX SDK's default when absent, which
        // assimp reports as 1). OriginalUnitScaleFactor is the authoring tool's unit, kept for
        // reference; the coordinates are in UnitScaleFactor's.
        const std::optional<double> factor = metadata_number(scene.mMetaData, "UnitScaleFactor");
        const double cm = factor ? round_to_float_digits(*factor) : 0.0;
        if (!factor)
            out.unit.source = "FBX without a UnitScaleFactor in assimp's metadata";
        else if (!(std::isfinite(cm) && cm > 0))
            out.unit.source =
                "FBX UnitScaleFactor " + format_scale(cm) + " is not a positive scale; ignored";
        else
            out.unit = {round_to_float_digits(10.0 * cm),
                        "FBX UnitScaleFactor " + format_scale(cm) + " (cm per unit)"};
    } else if (contains(format, "amf") || contains(format, "additive manufacturing")) {
        out.unit = amf_unit(path);
    } else if (contains(format, "3mf")) {
        // assimp reads 3MF's model from its ZIP package and drops <model unit>; reading it here
        // would take a ZIP reader of our own.
        out.unit.source = "assimp does not report 3MF's <model unit>";
    } else if (ext == "OBJ" || ext == "STL" || ext == "PLY" || ext == "OFF") {
        out.unit.source = ext + " declares none";
    } else {
        out.unit.source = "ov9d reads no unit from " + (ext.empty() ? "these" : ext) + " files";
    }
    return out;
}

// The file as assimp reads it, or an error that says what kind of file it is not.
const aiScene* read_scene(Assimp::Importer* importer, const MessageCapture& capture,
                          const std::string& path) {
    // Node transforms are applied by the walk below, not by aiProcess_PreTransformVertices, so
    // that a mirroring node keeps outward faces and a mesh without nodes counts as no triangles.
    // No aiProcess_JoinIdenticalVertices: it merges a NaN vertex into a neighbour (NaN compares
    // false), hiding it; MeshBuilder welds exact duplicates instead. No normal generation
    // either: a mesh without normals keeps none, and the renderer shades it flat.
    const unsigned flags =
        aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer->ReadFile(path, flags);
    if (scene == nullptr) {
        const std::string message = importer->GetErrorString();
        if (contains(message, "no faces") || contains(message, "orphaned"))
            throw Error(path,
                        "has no triangles (a point cloud, or only lines?); assimp: " + message);
        if (contains(message, "bad_alloc"))
            throw Error(path, "assimp ran out of memory reading it (a corrupt element count?)");
        throw Error(path, "assimp could not read it: " + message);
    }
    for (const std::string& message : capture.messages)
        if (contains(message, "out of range")) throw Error(path, "assimp: " + message);
    return scene;
}

// Depth-first over the node tree, world_from_node composed on the way down from
// `file_from_assimp` (which undoes a unit scale assimp applied to the root).
void add_node_meshes(const aiScene& scene, const Eigen::Matrix4d& file_from_assimp,
                     const std::vector<unsigned>& uv_channels, MeshBuilder* builder,
                     const std::string& path) {
    std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack;
    if (scene.mRootNode) stack.emplace_back(scene.mRootNode, file_from_assimp);
    while (!stack.empty()) {
        auto [node, parent] = stack.back();
        stack.pop_back();
        const Eigen::Matrix4d world_from_node = parent * to_eigen(node->mTransformation);
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            const unsigned m = node->mMeshes[i];
            if (m >= scene.mNumMeshes) throw Error(path, "a node names a mesh that is missing");
            const aiMesh& mesh = *scene.mMeshes[m];
            if (mesh.mMaterialIndex >= builder->mesh().materials.size())
                throw Error(path, "a mesh names a material that is missing");
            add_mesh(mesh, world_from_node, uv_channels[mesh.mMaterialIndex], builder, path);
        }
        for (unsigned c = node->mNumChildren; c-- > 0;)
            stack.emplace_back(node->mChildren[c], world_from_node);
    }
}

// Assimp's warnings, each once and at most five: repeats (one per bad face) would drown the log.
void report_assimp_messages(const MessageCapture& capture, const std::string& path) {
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
    const aiScene* scene = read_scene(&importer, capture, path);

    Mesh collected;
    TextureTable textures(scene, path, &collected);
    std::vector<unsigned> uv_channels(scene->mNumMaterials, 0);
    for (unsigned m = 0; m < scene->mNumMaterials; ++m)
        collected.materials.push_back(
            convert_material(*scene->mMaterials[m], &textures, &uv_channels[m]));
    if (collected.materials.empty()) collected.materials.push_back(Material{"default"});

    const DeclaredUnit declared = declared_unit(*scene, path);
    MeshBuilder builder(path);
    builder.mesh().materials = std::move(collected.materials);
    builder.mesh().textures = std::move(collected.textures);
    Eigen::Matrix4d file_from_assimp = Eigen::Matrix4d::Identity();
    file_from_assimp.topLeftCorner<3, 3>() /= declared.applied_scale;
    add_node_meshes(*scene, file_from_assimp, uv_channels, &builder, path);
    report_assimp_messages(capture, path);
    Mesh mesh = builder.finish();
    mesh.unit = declared.unit;
    return mesh;
}

}  // namespace ov9d
