#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <vector>

#include <tiny_gltf.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/mesh/importers.h"
#include "ov9d/mesh/mesh_builder.h"
#include "ov9d/mesh/texture_image.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

// tinygltf hands every image's file bytes to this loader; they are decoded later through
// OpenImageIO, so that a bad image is a warning naming it instead of a failed load. Images in a
// buffer view are left there: tinygltf passes their bytes without checking the view against its
// buffer, so GltfReader reads them itself, with the check.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    if (image->bufferView < 0 && bytes != nullptr && size > 0)
        image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

class GltfReader {
  public:
    GltfReader(const tinygltf::Model& model, const std::string& path)
        : model_(model), path_(path), builder_(path) {}

    Mesh read();

  private:
    // Values of an accessor as doubles, `components` per element, integer types converted as
    // the spec says (normalised or not). Checks every offset against the buffer.
    std::vector<double> read_accessor(int index, int components, const char* what) const;
    void read_raw(const tinygltf::Accessor& a, int bufferView, std::size_t byte_offset,
                  int component_type, std::size_t count, int components, bool normalized,
                  double* out, const char* what) const;

    void add_node_tree(int root, const Eigen::Matrix4d& world_from_parent);
    void add_primitive(const tinygltf::Primitive& p, const Eigen::Matrix4d& world_from_mesh);
    int material_index(int gltf_material);
    int texture_index(int gltf_texture);

    [[noreturn]] void fail(const std::string& what) const { throw Error(path_, what); }

    const tinygltf::Model& model_;
    const std::string& path_;
    MeshBuilder builder_;
    std::map<int, int> material_of_;  // glTF material (-1 = none) -> Mesh material
    std::map<int, int> texture_of_;   // glTF texture -> Mesh texture (-1 = failed)
};

Eigen::Matrix4d local_transform(const tinygltf::Node& node) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (node.matrix.size() == 16) {
        for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = node.matrix[i];  // column-major
        return m;
    }
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3)
        t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {
        // glTF stores x, y, z, w; Eigen's constructor takes w first.
        Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1],
                             node.rotation[2]);
        if (q.norm() > 0) t.rotate(q.normalized());
    }
    if (node.scale.size() == 3)
        t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
    return t.matrix();
}

double component_value(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            std::int8_t v;
            std::memcpy(&v, p, 1);
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? p[0] / 255.0 : p[0];
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
        default:
            return 0.0;
    }
}

void GltfReader::read_raw(const tinygltf::Accessor& a, int bufferView, std::size_t byte_offset,
                          int component_type, std::size_t count, int components, bool normalized,
                          double* out, const char* what) const {
    const std::string name = std::string(what) + " accessor '" + a.name + "'";
    if (bufferView < 0 || std::size_t(bufferView) >= model_.bufferViews.size())
        fail(name + " names a missing buffer view");
    const tinygltf::BufferView& view = model_.bufferViews[bufferView];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size())
        fail(name + " names a missing buffer");
    const std::vector<unsigned char>& data = model_.buffers[view.buffer].data;
    const int size = tinygltf::GetComponentSizeInBytes(std::uint32_t(component_type));
    if (size <= 0) fail(name + " has an unknown component type");
    const std::size_t element = std::size_t(size) * components;
    const std::size_t stride = view.byteStride != 0 ? view.byteStride : element;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        fail(name + ": buffer view runs past the end of its buffer");
    if (count == 0) return;
    if (count > data.size() || byte_offset > view.byteLength ||
        (count - 1) * stride + element > view.byteLength - byte_offset)
        fail(name + " runs past the end of its buffer view");
    const unsigned char* base = data.data() + view.byteOffset + byte_offset;
    for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < components; ++c)
            out[i * components + c] = component_value(base + i * stride + std::size_t(c) * size,
                                                      component_type, normalized);
}

std::vector<double> GltfReader::read_accessor(int index, int components, const char* what) const {
    if (index < 0 || std::size_t(index) >= model_.accessors.size())
        fail(std::string(what) + " names a missing accessor");
    const tinygltf::Accessor& a = model_.accessors[index];
    if (tinygltf::GetNumComponentsInType(std::uint32_t(a.type)) != components)
        fail(std::string(what) + " accessor '" + a.name + "' has the wrong type");
    std::size_t limit = 0;
    for (const tinygltf::Buffer& b : model_.buffers) limit += b.data.size();
    // Without a buffer view the values are zeros (possibly replaced by sparse ones); the count
    // then has nothing to be checked against, so cap it by the data there is.
    if (a.count > std::max<std::size_t>(limit, 1) * 4)
        fail(std::string(what) + " accessor '" + a.name + "' is larger than the file's data");
    std::vector<double> values(a.count * components, 0.0);
    if (a.bufferView >= 0)
        read_raw(a, a.bufferView, a.byteOffset, a.componentType, a.count, components, a.normalized,
                 values.data(), what);
    if (a.sparse.isSparse && a.sparse.count > 0) {
        const std::size_t n = std::size_t(a.sparse.count);
        if (n > a.count) fail(std::string(what) + " accessor '" + a.name + "': bad sparse count");
        std::vector<double> indices(n), replacements(n * components);
        read_raw(a, a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset),
                 a.sparse.indices.componentType, n, 1, false, indices.data(), what);
        read_raw(a, a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset),
                 a.componentType, n, components, a.normalized, replacements.data(), what);
        for (std::size_t i = 0; i < n; ++i) {
            if (indices[i] >= double(a.count))
                fail(std::string(what) + " accessor '" + a.name + "': sparse index out of range");
            std::copy_n(&replacements[i * components], components,
                        &values[std::size_t(indices[i]) * components]);
        }
    }
    return values;
}

// glTF's sampler constants (the OpenGL enums).
TextureWrap gltf_wrap(int mode) {
    switch (mode) {
        case 33071:
            return TextureWrap::Clamp;  // CLAMP_TO_EDGE
        case 33648:
            return TextureWrap::Mirror;  // MIRRORED_REPEAT
        default:
            return TextureWrap::Repeat;  // REPEAT (10497) and anything unknown
    }
}

int GltfReader::texture_index(int gltf_texture) {
    if (gltf_texture < 0) return -1;
    if (std::size_t(gltf_texture) >= model_.textures.size()) {
        warn(path_, "a material names missing texture " + std::to_string(gltf_texture));
        return -1;
    }
    const int image = model_.textures[gltf_texture].source;
    if (image < 0 || std::size_t(image) >= model_.images.size()) {
        warn(path_, "texture " + std::to_string(gltf_texture) +
                        " has no image ov9d can read (an extension's format?); rendering "
                        "untextured");
        return -1;
    }
    // Keyed by texture, not image: two textures may share an image with different samplers.
    auto found = texture_of_.find(gltf_texture);
    if (found != texture_of_.end()) return found->second;

    const tinygltf::Image& img = model_.images[image];
    std::string source = path_ + "#image" + std::to_string(image);
    if (!img.uri.empty() && img.uri.rfind("data:", 0) != 0)
        source = (fs::path(path_).parent_path() / img.uri).string();
    std::string why;
    std::optional<Texture> texture;
    if (img.bufferView >= 0) {
        const std::vector<unsigned char>* data = nullptr;
        std::size_t offset = 0, length = 0;
        if (std::size_t(img.bufferView) < model_.bufferViews.size()) {
            const tinygltf::BufferView& view = model_.bufferViews[img.bufferView];
            if (view.buffer >= 0 && std::size_t(view.buffer) < model_.buffers.size()) {
                data = &model_.buffers[view.buffer].data;
                offset = view.byteOffset;
                length = view.byteLength;
            }
        }
        if (data == nullptr || offset > data->size() || length > data->size() - offset)
            why = "its buffer view runs past the end of its buffer";
        else
            texture = read_texture_memory(data->data() + offset, length, source, &why);
    } else if (img.image.empty()) {
        why = img.uri.empty() ? "image data is empty" : "file not found";
    } else {
        texture = read_texture_memory(img.image.data(), img.image.size(), source, &why);
    }
    int index = -1;
    if (texture) {
        const int sampler = model_.textures[gltf_texture].sampler;
        if (sampler >= 0 && std::size_t(sampler) < model_.samplers.size()) {
            texture->wrap_u = gltf_wrap(model_.samplers[sampler].wrapS);
            texture->wrap_v = gltf_wrap(model_.samplers[sampler].wrapT);
        }
        builder_.mesh().textures.push_back(std::move(*texture));
        index = static_cast<int>(builder_.mesh().textures.size()) - 1;
    } else {
        warn(path_, "texture '" + source + "': " + why + "; rendering untextured");
    }
    texture_of_.emplace(gltf_texture, index);
    return index;
}

int GltfReader::material_index(int gltf_material) {
    if (gltf_material >= 0 && std::size_t(gltf_material) >= model_.materials.size())
        gltf_material = -1;
    auto found = material_of_.find(gltf_material);
    if (found != material_of_.end()) return found->second;

    Material m;
    if (gltf_material >= 0) {
        const tinygltf::Material& g = model_.materials[gltf_material];
        m.name = g.name;
        const auto& pbr = g.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4)
            m.base_color_factor = Eigen::Vector4d(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                                  pbr.baseColorFactor[2], pbr.baseColorFactor[3])
                                      .cast<float>();
        m.metallic = static_cast<float>(pbr.metallicFactor);
        m.roughness = static_cast<float>(pbr.roughnessFactor);
        if (g.emissiveFactor.size() == 3)
            m.emission =
                Eigen::Vector3d(g.emissiveFactor[0], g.emissiveFactor[1], g.emissiveFactor[2])
                    .cast<float>();
        m.base_color_texture = texture_index(pbr.baseColorTexture.index);
        m.metallic_roughness_texture = texture_index(pbr.metallicRoughnessTexture.index);
        m.normal_texture = texture_index(g.normalTexture.index);
    } else {
        m.name = "default";
    }
    builder_.mesh().materials.push_back(m);
    const int index = static_cast<int>(builder_.mesh().materials.size()) - 1;
    material_of_.emplace(gltf_material, index);
    return index;
}

void GltfReader::add_primitive(const tinygltf::Primitive& p,
                               const Eigen::Matrix4d& world_from_mesh) {
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
        return;  // points and lines: nothing to render
    auto attribute = [&](const std::string& name) {
        auto it = p.attributes.find(name);
        return it == p.attributes.end() ? -1 : it->second;
    };
    const int position_accessor = attribute("POSITION");
    if (position_accessor < 0) return;
    const std::vector<double> positions = read_accessor(position_accessor, 3, "POSITION");
    const std::size_t vertex_count = positions.size() / 3;

    const int material = material_index(p.material);
    int uv_set = 0;
    if (p.material >= 0 && std::size_t(p.material) < model_.materials.size())
        uv_set = model_.materials[p.material].pbrMetallicRoughness.baseColorTexture.texCoord;
    std::vector<double> uvs, normals;
    if (int a = attribute("TEXCOORD_" + std::to_string(uv_set)); a >= 0)
        uvs = read_accessor(a, 2, "TEXCOORD");
    else if (int a0 = attribute("TEXCOORD_0"); a0 >= 0)
        uvs = read_accessor(a0, 2, "TEXCOORD");
    if (int a = attribute("NORMAL"); a >= 0) normals = read_accessor(a, 3, "NORMAL");
    if (!uvs.empty() && uvs.size() / 2 != vertex_count)
        fail("TEXCOORD count differs from POSITION");
    if (!normals.empty() && normals.size() / 3 != vertex_count)
        fail("NORMAL count differs from POSITION");

    std::vector<std::uint32_t> indices;
    if (p.indices >= 0) {
        const std::vector<double> raw = read_accessor(p.indices, 1, "indices");
        indices.reserve(raw.size());
        for (double v : raw) {
            if (!(v >= 0 && v < double(vertex_count)))
                fail("an index (" + std::to_string(static_cast<long long>(v)) +
                     ") is out of range for " + std::to_string(vertex_count) + " vertices");
            indices.push_back(static_cast<std::uint32_t>(v));
        }
    } else {
        indices.resize(vertex_count);
        for (std::size_t i = 0; i < vertex_count; ++i) indices[i] = std::uint32_t(i);
    }

    const Eigen::Matrix3d linear = world_from_mesh.topLeftCorner<3, 3>();
    const Eigen::Vector3d offset = world_from_mesh.topRightCorner<3, 1>();
    const Eigen::Matrix3d normal_matrix = linear.inverse().transpose();
    // The spec: a node with a negative determinant flips the winding order.
    const bool mirrored = linear.determinant() < 0;

    // Added as triangles use them, so that unused vertices stay out of the bounding box.
    std::vector<int> position_index(vertex_count, -1);
    auto position_of = [&](std::uint32_t v) {
        if (position_index[v] < 0) {
            const Eigen::Vector3d local(positions[3 * v], positions[3 * v + 1],
                                        positions[3 * v + 2]);
            position_index[v] = builder_.add_position((linear * local + offset).cast<float>());
        }
        return position_index[v];
    };

    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (mirrored) std::swap(b, c);
        const std::uint32_t v[3] = {a, b, c};
        Eigen::Vector3i tri;
        Eigen::Vector3f n[3];
        Eigen::Vector2f uv[3];
        for (int k = 0; k < 3; ++k) {
            tri[k] = position_of(v[k]);
            if (!normals.empty())
                n[k] = (normal_matrix * Eigen::Vector3d(normals[3 * v[k]], normals[3 * v[k] + 1],
                                                        normals[3 * v[k] + 2]))
                           .cast<float>();
            // glTF's uv convention is Mesh's: v = 0 at the image's top row.
            if (!uvs.empty())
                uv[k] = Eigen::Vector2f(float(uvs[2 * v[k]]), float(uvs[2 * v[k] + 1]));
        }
        builder_.add_triangle(tri, material, normals.empty() ? nullptr : n,
                              uvs.empty() ? nullptr : uv);
    };
    const std::size_t n = indices.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        for (std::size_t i = 0; i + 2 < n; i += 3) emit(indices[i], indices[i + 1], indices[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 0; i + 2 < n; ++i)
            if (i % 2 == 0)
                emit(indices[i], indices[i + 1], indices[i + 2]);
            else
                emit(indices[i + 1], indices[i], indices[i + 2]);
    } else {
        for (std::size_t i = 1; i + 1 < n; ++i) emit(indices[0], indices[i], indices[i + 1]);
    }
}

void GltfReader::add_node_tree(int root, const Eigen::Matrix4d& world_from_parent) {
    struct Pending {
        int node;
        Eigen::Matrix4d world_from_parent;
        std::size_t depth;
    };
    std::vector<Pending> stack{{root, world_from_parent, 0}};
    while (!stack.empty()) {
        Pending item = stack.back();
        stack.pop_back();
        if (item.node < 0 || std::size_t(item.node) >= model_.nodes.size())
            fail("the scene names missing node " + std::to_string(item.node));
        // A tree is at most as deep as it has nodes; deeper means a cycle.
        if (item.depth > model_.nodes.size()) fail("the node hierarchy has a cycle");
        const tinygltf::Node& node = model_.nodes[item.node];
        const Eigen::Matrix4d world_from_node = item.world_from_parent * local_transform(node);
        if (!world_from_node.allFinite())
            fail("node '" + node.name + "' has a non-finite transform");
        if (node.mesh >= 0) {
            if (std::size_t(node.mesh) >= model_.meshes.size())
                fail("node '" + node.name + "' names a missing mesh");
            for (const tinygltf::Primitive& p : model_.meshes[node.mesh].primitives)
                add_primitive(p, world_from_node);
        }
        for (auto c = node.children.rbegin(); c != node.children.rend(); ++c)
            stack.push_back({*c, world_from_node, item.depth + 1});
    }
}

Mesh GltfReader::read() {
    for (const std::string& ext : model_.extensionsRequired)
        if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression")
            fail("uses " + ext + ", which ov9d cannot decode");

    std::vector<int> roots;
    int scene = model_.defaultScene;
    if (scene < 0 || std::size_t(scene) >= model_.scenes.size())
        scene = model_.scenes.empty() ? -1 : 0;
    if (scene >= 0) {
        roots = model_.scenes[scene].nodes;
    } else {
        // No scene: every node that is nobody's child.
        std::vector<bool> is_child(model_.nodes.size(), false);
        for (const tinygltf::Node& n : model_.nodes)
            for (int c : n.children)
                if (c >= 0 && std::size_t(c) < is_child.size()) is_child[c] = true;
        for (std::size_t i = 0; i < model_.nodes.size(); ++i)
            if (!is_child[i]) roots.push_back(static_cast<int>(i));
    }
    for (int root : roots) add_node_tree(root, Eigen::Matrix4d::Identity());
    return builder_.finish();
}

}  // namespace

Mesh import_gltf(const std::string& path) {
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&keep_image_bytes, nullptr);
    std::string err, warnings;
    const std::string ext = fs::path(path).extension().string();
    const bool binary = ext.size() == 4 && (ext[1] == 'g' || ext[1] == 'G') &&
                        (ext[2] == 'l' || ext[2] == 'L') && (ext[3] == 'b' || ext[3] == 'B');
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warnings, path)
                           : loader.LoadASCIIFromFile(&model, &err, &warnings, path);
    auto trim = [](std::string s) {
        while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
        std::replace(s.begin(), s.end(), '\n', ' ');
        return s;
    };
    if (!ok) throw Error(path, "tinygltf could not read it: " + trim(err.empty() ? warnings : err));
    // Missing external images are reported per texture below, with their names.
    if (!warnings.empty() && warnings.find("image") == std::string::npos)
        warn(path, "tinygltf: " + trim(warnings));
    Mesh mesh = GltfReader(model, path).read();
    mesh.unit = {1000.0, "glTF: metres by specification"};
    return mesh;
}

}  // namespace ov9d
