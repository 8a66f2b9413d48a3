#include "ov9d/mesh/load_mesh.h"

#include <cmath>
#include <filesystem>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "mesh_test_util.h"
#include "ov9d/core/error.h"
#include "ov9d/mesh/model.h"
#include "ov9d/mesh/texture_image.h"

namespace ov9d {
namespace {

using test::LogCapture;
using test::mesh_data;
using test::TempDir;

template <typename T>
void append(std::string* s, std::initializer_list<T> values) {
    for (T v : values) s->append(reinterpret_cast<const char*>(&v), sizeof v);
}

Eigen::Vector3d extents(const Mesh& mesh) {
    Eigen::Vector3d min, size;
    bounding_box(mesh.positions, &min, &size);
    return size;
}

// The table of tests/data/meshes/README.md: extents in file units, to the table's precision.
// Duck, CesiumMilkTruck and teapot differ from the copied table; the README says why.
struct TableMesh {
    const char* file;
    Eigen::Vector3d extents;
    double tolerance;
};

const TableMesh kTable[] = {
    {"fuze.obj", {0.0726, 0.0735, 0.2151}, 0.001},
    {"Duck.glb", {1.655, 1.540, 1.153}, 0.01},
    {"CesiumMilkTruck.glb", {4.869, 2.583, 2.792}, 0.005},
    {"bunny.ply", {0.155, 0.153, 0.120}, 0.001},
    {"cylinder.stl", {2, 2, 8}, 0.01},
    {"torus.STL", {3, 3, 1}, 0.01},
    {"plate_holes.STL", {203.2, 304.8, 12.7}, 0.05},
    {"BoxTextured.glb", {1, 1, 1}, 1e-6},
    {"teapot.stl", {63.17, 39.31, 29.48}, 0.01},
};

TEST(MeshLoad, ExtentsMatchTheDataReadme) {
    for (const TableMesh& row : kTable) {
        SCOPED_TRACE(row.file);
        LogCapture log;
        const Mesh mesh = load_mesh(mesh_data(row.file));
        EXPECT_FALSE(mesh.triangles.empty());
        const Eigen::Vector3d size = extents(mesh);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(size[k], row.extents[k], row.tolerance) << k;
    }
}

TEST(MeshLoad, FuzeInMillimetres) {
    const Model model = canonicalize(load_mesh(mesh_data("fuze.obj")), 1000.0);
    EXPECT_NEAR(model.info.bbox_size_mm.x(), 72.6, 0.5);
    EXPECT_NEAR(model.info.bbox_size_mm.y(), 73.5, 0.5);
    EXPECT_NEAR(model.info.bbox_size_mm.z(), 215.1, 0.5);
}

TEST(MeshLoad, CesiumMilkTruckNodeTransformsApplied) {
    // The wheels are one mesh instanced by two nodes that move it from the origin to the axles
    // (y = 0.4277, x = -1.35 and +1.43). Ignoring the transforms would leave both wheels at the
    // origin, poking 0.43 below the chassis: y extent 3.012 instead of 2.583, which is also
    // what the copied README table says.
    const Mesh mesh = load_mesh(mesh_data("CesiumMilkTruck.glb"));
    Eigen::Vector3d min, size;
    bounding_box(mesh.positions, &min, &size);
    EXPECT_NEAR(size.x(), 4.869, 0.005);
    EXPECT_NEAR(size.y(), 2.583, 0.005);
    EXPECT_NEAR(size.z(), 2.792, 0.005);
    EXPECT_NEAR(min.y(), 0.0, 0.005);  // wheels touch the ground
    EXPECT_EQ(mesh.materials.size(), 4u);
    EXPECT_TRUE(mesh.textured());
    // Both wheel instances are there: points around both axles at the wheel's lowest height.
    bool front = false, back = false;
    for (const Eigen::Vector3f& p : mesh.positions) {
        if (p.y() > 0.02) continue;
        front |= std::abs(p.x() - 1.4327) < 0.2;
        back |= std::abs(p.x() + 1.3523) < 0.2;
    }
    EXPECT_TRUE(front);
    EXPECT_TRUE(back);
}

TEST(MeshLoad, DuckRootScaleApplied) {
    // Duck.glb's root node scales by 0.01: its vertices span ~165 units, the scene 1.65.
    const Mesh mesh = load_mesh(mesh_data("Duck.glb"));
    EXPECT_NEAR(extents(mesh).x(), 1.6548, 0.001);
    ASSERT_EQ(mesh.textures.size(), 1u);
    EXPECT_EQ(mesh.textures[0].width, 512);
    EXPECT_EQ(mesh.textures[0].height, 512);
}

TEST(MeshLoad, FuzeTextureWithSpaceInItsName) {
    LogCapture log;
    const Mesh mesh = load_mesh(mesh_data("fuze.obj"));
    ASSERT_TRUE(mesh.textured()) << log.joined();
    ASSERT_EQ(mesh.textures.size(), 1u);
    const Texture& t = mesh.textures[0];
    EXPECT_EQ(std::filesystem::path(t.source).filename().string(), "fuze uv.jpg");
    EXPECT_GE(t.channels, 1);
    EXPECT_EQ(t.width, 1024);
    EXPECT_EQ(t.height, 1024);
    EXPECT_EQ(t.texels.size(), std::size_t(1024) * 1024 * t.channels);
    EXPECT_EQ(mesh.corner_uvs.size(), 3 * mesh.triangles.size());
    EXPECT_EQ(mesh.corner_normals.size(), 3 * mesh.triangles.size());
    // The MTL: Kd 1 1 1, Ks 1 1 1, Ns 0, map_Kd "fuze uv.jpg".
    bool found = false;
    for (const Material& m : mesh.materials) {
        if (m.base_color_texture != 0) continue;
        found = true;
        EXPECT_EQ(m.name, "a-super-duper-material");
        EXPECT_FLOAT_EQ(m.base_color_factor.x(), 1.0f);
        EXPECT_FLOAT_EQ(m.base_color_factor.w(), 1.0f);  // MeshLab's `Tr 1` is not transparency
        EXPECT_FLOAT_EQ(m.specular.x(), 1.0f);
    }
    EXPECT_TRUE(found);
    EXPECT_FALSE(log.contains("opacity")) << log.joined();
}

TEST(MeshLoad, PlyWithoutNormalsKeepsNone) {
    const Mesh mesh = load_mesh(mesh_data("bunny.ply"));
    EXPECT_FALSE(mesh.has_normals());  // no generated normals; the renderer shades flat
    EXPECT_FALSE(mesh.has_uvs());
    EXPECT_FALSE(mesh.textured());
    EXPECT_EQ(mesh.triangles.size(), 16301u);
}

TEST(MeshLoad, PerCornerNormalsSurviveSeams) {
    // BoxTextured: 8 corners of a cube, each shared by three faces with different normals.
    const Mesh mesh = load_mesh(mesh_data("BoxTextured.glb"));
    EXPECT_EQ(mesh.positions.size(), 8u);
    ASSERT_EQ(mesh.triangles.size(), 12u);
    ASSERT_TRUE(mesh.has_normals());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Eigen::Vector3i& tri = mesh.triangles[t];
        const Eigen::Vector3f face = (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                                         .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]])
                                         .normalized();
        for (int k = 0; k < 3; ++k)
            EXPECT_GT(face.dot(mesh.corner_normals[3 * t + k]), 0.999f) << t;  // outward, flat
    }
}

// ---- uv conventions: texel lookups must agree with the picture ----

// A 2 x 2 image: top row red, green; bottom row blue, white (OpenImageIO: row 0 = top).
void write_quadrant_png(const std::string& path) {
    const unsigned char pixels[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path, OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels));
    ASSERT_TRUE(out->close());
}

using Rgb = std::array<int, 3>;
const Rgb kRed{255, 0, 0}, kGreen{0, 255, 0}, kBlue{0, 0, 255}, kWhite{255, 255, 255};

Rgb rgb(const std::array<std::uint8_t, 4>& t) {
    return {t[0], t[1], t[2]};
}

// The texel at a point of a triangle, the uv interpolated from the corners.
Rgb texel_at(const Mesh& mesh, std::size_t t, const Eigen::Vector3f& bary) {
    Eigen::Vector2f uv = Eigen::Vector2f::Zero();
    for (int k = 0; k < 3; ++k) uv += bary[k] * mesh.corner_uvs[3 * t + k];
    const int tex = mesh.materials[mesh.triangle_materials[t]].base_color_texture;
    return rgb(texel_nearest(mesh.textures.at(tex), uv));
}

// The barycentric weights of `p` in triangle t, or nothing if it lies outside.
std::optional<Eigen::Vector3f> barycentric(const Mesh& mesh, std::size_t t,
                                           const Eigen::Vector3f& p) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3f a = mesh.positions[tri[0]], b = mesh.positions[tri[1]],
                          c = mesh.positions[tri[2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    if (std::abs(n.normalized().dot(p - a)) > 1e-4f) return std::nullopt;  // not in its plane
    const float area = n.squaredNorm();
    Eigen::Vector3f w((c - b).cross(p - b).dot(n) / area, (a - c).cross(p - c).dot(n) / area,
                      (b - a).cross(p - a).dot(n) / area);
    if (w.minCoeff() < -1e-5f) return std::nullopt;
    return w;
}

std::optional<Rgb> texel_at_point(const Mesh& mesh, const Eigen::Vector3f& p) {
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (auto w = barycentric(mesh, t, p)) return texel_at(mesh, t, *w);
    return std::nullopt;
}

TEST(MeshTexture, ObjUvsFollowTheImage) {
    // OBJ's vt has v = 0 at the image's bottom row: the quad's corner at the origin has vt 0 0
    // and must show the bottom-left (blue) quadrant. The texture name has a space.
    TempDir dir;
    write_quadrant_png(dir.file("quad tex.png"));
    dir.write("quad.mtl",
              "newmtl checker\nKd 0.5 0.25 1\nKs 0.1 0.2 0.3\nNs 42\n"
              "map_Kd quad tex.png\n");
    const std::string obj = dir.write(
        "quad.obj",
        "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "vn 0 0 1\nusemtl checker\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n");
    LogCapture log;
    const Mesh mesh = load_mesh(obj);
    ASSERT_TRUE(mesh.textured()) << log.joined();
    ASSERT_EQ(mesh.triangles.size(), 2u);
    // Mesh's convention is glTF's: the origin corner (OBJ vt 0 0) has v = 1.
    for (std::size_t c = 0; c < mesh.corner_uvs.size(); ++c) {
        const Eigen::Vector3f& p = mesh.positions[mesh.triangles[c / 3][c % 3]];
        EXPECT_FLOAT_EQ(mesh.corner_uvs[c].x(), p.x());
        EXPECT_FLOAT_EQ(mesh.corner_uvs[c].y(), 1.0f - p.y());
    }
    EXPECT_EQ(texel_at_point(mesh, {0.1f, 0.1f, 0}), kBlue);
    EXPECT_EQ(texel_at_point(mesh, {0.9f, 0.1f, 0}), kWhite);
    EXPECT_EQ(texel_at_point(mesh, {0.1f, 0.9f, 0}), kRed);
    EXPECT_EQ(texel_at_point(mesh, {0.9f, 0.9f, 0}), kGreen);

    const Material& m = mesh.materials[mesh.triangle_materials[0]];
    EXPECT_EQ(m.name, "checker");
    EXPECT_TRUE(m.base_color_factor.isApprox(Eigen::Vector4f(0.5f, 0.25f, 1.0f, 1.0f)));
    EXPECT_TRUE(m.specular.isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.3f)));
    EXPECT_FLOAT_EQ(m.shininess, 42.0f);
}

std::string base64(const std::string& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint8_t(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= std::uint8_t(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) v |= std::uint8_t(bytes[i + 2]);
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[v & 63] : '=';
    }
    return out;
}

// One triangle (0,0,0) (1,0,0) (0,1,0) with uvs (0.1,0.1) (0.9,0.1) (0.1,0.9), under a node
// that translates by (10, 0, 0) and a child node with `child_transform` (glTF JSON members).
// `image_uri` is the texture's uri, or a whole JSON image object if it starts with '{'.
std::string write_triangle_gltf(const TempDir& dir, const std::string& child_transform,
                                const std::string& image_uri, int index_value = 2,
                                const std::string& textures = R"([{"source": 0}])") {
    std::string buffer;
    append<float>(&buffer, {0, 0, 0, 1, 0, 0, 0, 1, 0});                    // 36 bytes positions
    append<float>(&buffer, {0.1f, 0.1f, 0.9f, 0.1f, 0.1f, 0.9f});           // 24 bytes uvs
    append<std::uint16_t>(&buffer, {0, 1, std::uint16_t(index_value), 0});  // 6 + 2 padding
    const std::string json = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [{"translation": [10, 0, 0], "children": [1]}, {"mesh": 0)" +
                             child_transform + R"(}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2,
                              "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                 "baseColorFactor": [1, 0.5, 0.25, 1], "metallicFactor": 0.25,
                 "roughnessFactor": 0.75}}],
  "textures": )" + textures + R"(,
  "samplers": [{"wrapS": 33071, "wrapT": 33648}],
  "images": [)" + (image_uri[0] == '{' ? image_uri : "{\"uri\": \"" + image_uri + "\"}") +
                             R"(],
  "buffers": [{"byteLength": 68, "uri": "data:application/octet-stream;base64,)" +
                             base64(buffer) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                  {"buffer": 0, "byteOffset": 60, "byteLength": 6}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
    {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}]
})";
    return dir.write("triangle.gltf", json);
}

TEST(MeshTexture, GltfUvsAndExternalTexture) {
    // glTF's uv has v = 0 at the image's top row, Mesh's convention: uv (0.1, 0.1) is red.
    TempDir dir;
    write_quadrant_png(dir.file("quadrants.png"));
    const std::string path = write_triangle_gltf(dir, R"(, "scale": [2, 2, 2])", "quadrants.png");
    LogCapture log;
    const Mesh mesh = load_mesh(path);
    ASSERT_TRUE(mesh.textured()) << log.joined();
    ASSERT_EQ(mesh.triangles.size(), 1u);
    EXPECT_TRUE(mesh.corner_uvs[0].isApprox(Eigen::Vector2f(0.1f, 0.1f)));
    EXPECT_EQ(texel_at(mesh, 0, {1, 0, 0}), kRed);
    EXPECT_EQ(texel_at(mesh, 0, {0, 1, 0}), kGreen);
    EXPECT_EQ(texel_at(mesh, 0, {0, 0, 1}), kBlue);
    // Node transforms compose: world = translate(10,0,0) * scale(2) * p.
    EXPECT_TRUE(mesh.positions[mesh.triangles[0][0]].isApprox(Eigen::Vector3f(10, 0, 0)));
    EXPECT_TRUE(mesh.positions[mesh.triangles[0][1]].isApprox(Eigen::Vector3f(12, 0, 0)));
    EXPECT_TRUE(mesh.positions[mesh.triangles[0][2]].isApprox(Eigen::Vector3f(10, 2, 0)));
    const Material& m = mesh.materials[mesh.triangle_materials[0]];
    EXPECT_TRUE(m.base_color_factor.isApprox(Eigen::Vector4f(1, 0.5f, 0.25f, 1)));
    EXPECT_FLOAT_EQ(m.metallic, 0.25f);
    EXPECT_FLOAT_EQ(m.roughness, 0.75f);
}

TEST(MeshTexture, GltfSamplerWrapModesReachTheTexture) {
    TempDir dir;
    write_quadrant_png(dir.file("quadrants.png"));
    // Texture 0 has sampler 0 (clamp in u, mirror in v); without a sampler glTF repeats.
    Mesh with = load_mesh(
        write_triangle_gltf(dir, "", "quadrants.png", 2, R"([{"source": 0, "sampler": 0}])"));
    ASSERT_EQ(with.textures.size(), 1u);
    EXPECT_EQ(with.textures[0].wrap_u, TextureWrap::Clamp);
    EXPECT_EQ(with.textures[0].wrap_v, TextureWrap::Mirror);
    Mesh without = load_mesh(write_triangle_gltf(dir, "", "quadrants.png"));
    EXPECT_EQ(without.textures[0].wrap_u, TextureWrap::Repeat);
    EXPECT_EQ(without.textures[0].wrap_v, TextureWrap::Repeat);
}

TEST(MeshTexture, GltfMirroringNodeKeepsFacesOutward) {
    TempDir dir;
    write_quadrant_png(dir.file("quadrants.png"));
    const Mesh mesh =
        load_mesh(write_triangle_gltf(dir, R"(, "scale": [-1, 1, 1])", "quadrants.png"));
    ASSERT_EQ(mesh.triangles.size(), 1u);
    const Eigen::Vector3i& t = mesh.triangles[0];
    const Eigen::Vector3f n = (mesh.positions[t[1]] - mesh.positions[t[0]])
                                  .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    EXPECT_GT(n.z(), 0);  // the source triangle faces +z; mirroring x must not turn it around
}

TEST(MeshTexture, BoxTexturedSkyIsUp) {
    // BoxTextured's image has sky (blue) in its top half and a hill (green) in its bottom
    // half, and every side face maps v = 0 to its top edge: sampled through the mesh's uvs, the
    // upper part of each side face is blue and the lower part green.
    const Mesh mesh = load_mesh(mesh_data("BoxTextured.glb"));
    ASSERT_TRUE(mesh.textured());
    const Eigen::Vector3f sides[] = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const Eigen::Vector3f& n : sides) {
        SCOPED_TRACE(n.transpose());
        const Eigen::Vector3f centre = 0.5f * n;
        const auto up = texel_at_point(mesh, centre + Eigen::Vector3f(0, 0.3f, 0));
        const auto down = texel_at_point(mesh, centre + Eigen::Vector3f(0, -0.35f, 0));
        ASSERT_TRUE(up && down);
        EXPECT_GT((*up)[2], (*up)[0] + 60) << "sky: blue over red";
        EXPECT_GT((*up)[2], (*up)[1]) << "sky: blue over green";
        EXPECT_GT((*down)[1], (*down)[0] + 30) << "hill: green over red";
        EXPECT_GT((*down)[1], (*down)[2] + 30) << "hill: green over blue";
    }
}

TEST(MeshTexture, MissingObjTextureWarnsAndRendersUntextured) {
    TempDir dir;
    dir.write("m.mtl", "newmtl m\nKd 0.2 0.4 0.6\nmap_Kd gone away.png\n");
    const std::string obj =
        dir.write("m.obj",
                  "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\n"
                  "f 1/1 2/2 3/3\n");
    LogCapture log;
    const Mesh mesh = load_mesh(obj);
    EXPECT_FALSE(mesh.textured());
    EXPECT_TRUE(mesh.textures.empty());
    const Material& m = mesh.materials[mesh.triangle_materials[0]];
    EXPECT_EQ(m.base_color_texture, -1);
    EXPECT_TRUE(m.base_color_factor.head<3>().isApprox(Eigen::Vector3f(0.2f, 0.4f, 0.6f)));
    EXPECT_TRUE(log.contains(obj)) << log.joined();
    EXPECT_TRUE(log.contains("gone away.png")) << log.joined();
}

TEST(MeshTexture, MissingGltfImageWarnsAndRendersUntextured) {
    TempDir dir;
    const std::string path = write_triangle_gltf(dir, "", "not_there.png");
    LogCapture log;
    const Mesh mesh = load_mesh(path);
    EXPECT_FALSE(mesh.textured());
    EXPECT_EQ(mesh.materials[0].base_color_texture, -1);
    EXPECT_TRUE(log.contains("not_there.png")) << log.joined();
    EXPECT_TRUE(log.contains(path)) << log.joined();
}

TEST(MeshTexture, ImageBufferViewPastItsBufferWarns) {
    TempDir dir;
    const std::string path =
        write_triangle_gltf(dir, "", R"({"bufferView": 3, "mimeType": "image/png"})");
    // Add a fourth buffer view, 1000 bytes long, to the 68-byte buffer.
    std::string json = test::read_text(path);
    const std::string views = R"({"buffer": 0, "byteOffset": 60, "byteLength": 6}])";
    json.replace(json.find(views), views.size(),
                 R"({"buffer": 0, "byteOffset": 60, "byteLength": 6},
                  {"buffer": 0, "byteOffset": 8, "byteLength": 1000}])");
    dir.write("triangle.gltf", json);
    LogCapture log;
    try {
        const Mesh mesh = load_mesh(path);
        EXPECT_FALSE(mesh.textured());
        EXPECT_TRUE(log.contains("buffer view")) << log.joined();
    } catch (const Error& e) {  // tinygltf may refuse the view itself
        EXPECT_EQ(e.file(), path);
    }
}

TEST(MeshTexture, UndecodableTextureWarns) {
    TempDir dir;
    dir.write("bad.png", "this is not a png");
    const std::string path = write_triangle_gltf(dir, "", "bad.png");
    LogCapture log;
    const Mesh mesh = load_mesh(path);
    EXPECT_FALSE(mesh.textured());
    EXPECT_TRUE(log.contains("bad.png")) << log.joined();
}

// ---- errors: each one an ov9d::Error naming the file ----

void expect_error(const std::string& path, const std::string& reason_part) {
    try {
        load_mesh(path);
        ADD_FAILURE() << path << " loaded; expected an error containing '" << reason_part << "'";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(e.reason().find(reason_part), std::string::npos)
            << "reason: " << e.reason() << "\nexpected to contain: " << reason_part;
    }
}

TEST(MeshErrors, FileProblems) {
    TempDir dir;
    expect_error(dir.file("nothing.obj"), "not found");
    std::filesystem::create_directories(dir.file("folder.obj"));
    expect_error(dir.file("folder.obj"), "directory");
    expect_error(dir.write("empty.obj", ""), "empty");
    expect_error(dir.write("empty.glb", ""), "empty");
    expect_error(dir.write("notes.txt", "v 0 0 0\n"), "unsupported mesh format '.txt'");
    expect_error(dir.write("noext", "v 0 0 0\n"), "unsupported mesh format");
}

TEST(MeshErrors, NonFiniteVertices) {
    TempDir dir;
    expect_error(dir.write("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "NaN or infinite");
    expect_error(dir.write("inf.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
                 "NaN or infinite");
    expect_error(dir.write("nan.ply",
                           "ply\nformat ascii 1.0\nelement vertex 3\n"
                           "property float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\n"
                           "end_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
                 "NaN or infinite");
    std::string binary =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    append<float>(&binary, {0, 0, 0, 1, std::nanf(""), 0, 0, 1, 0});
    append<std::uint8_t>(&binary, {3});
    append<std::int32_t>(&binary, {0, 1, 2});
    expect_error(dir.write("nan_binary.ply", binary), "NaN or infinite");
    expect_error(dir.write("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
                 "NaN or infinite");
    expect_error(dir.write("inf.stl",
                           "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                           "vertex 1 inf 0\nvertex 0 1 0\nendloop\nendfacet\n"
                           "endsolid x\n"),
                 "NaN or infinite");
}

TEST(MeshErrors, NoTriangles) {
    TempDir dir;
    expect_error(dir.write("cloud.ply",
                           "ply\nformat ascii 1.0\nelement vertex 3\n"
                           "property float x\nproperty float y\nproperty float z\n"
                           "end_header\n0 0 0\n1 0 0\n0 1 0\n"),
                 "no triangles");
    expect_error(dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\np 3\n"),
                 "no triangles");
    TempDir gdir;
    std::string gltf = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0})";
    expect_error(gdir.write("empty_scene.gltf", gltf), "no triangles");
}

TEST(MeshErrors, IndicesOutOfRange) {
    TempDir dir;
    expect_error(dir.write("oor.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"), "out of range");
    expect_error(dir.write("oor.ply",
                           "ply\nformat ascii 1.0\nelement vertex 3\n"
                           "property float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\n"
                           "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"),
                 "out of range");
    // assimp's OFF reader clamps the index and only logs it.
    expect_error(dir.write("oor.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"),
                 "out of range");
    TempDir gdir;
    write_quadrant_png(gdir.file("quadrants.png"));
    expect_error(write_triangle_gltf(gdir, "", "quadrants.png", 7), "out of range");
}

TEST(MeshErrors, CorruptCounts) {
    TempDir dir;
    // The counts of assimp's OutOfMemory.off: without the header check assimp fills ~24 GB.
    expect_error(dir.write("huge.off", "OFF\n353535235358 6 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                 "header declares");
    expect_error(dir.write("huge.ply",
                           "ply\nformat binary_little_endian 1.0\n"
                           "element vertex 1347917086\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n0000"),
                 "header declares");
    // A binary STL whose facet count promises more than the file holds.
    std::string stl(80, ' ');
    append<std::uint32_t>(&stl, {1000000});
    stl += std::string(50, '\0');
    expect_error(dir.write("short.stl", stl), "assimp");
}

TEST(MeshErrors, BrokenGltf) {
    TempDir dir;
    expect_error(dir.write("garbage.glb", "glTF but not really a binary glTF file"), "tinygltf");
    expect_error(dir.write("broken.gltf", "{\"asset\": {\"version\": \"2.0\"}, "), "tinygltf");
    expect_error(dir.write("nobuffer.gltf", R"({"asset": {"version": "2.0"},
        "buffers": [{"byteLength": 12, "uri": "missing.bin"}]})"),
                 "tinygltf");
    // An accessor reaching past its buffer view.
    std::string bad = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "buffers": [{"byteLength": 12, "uri": "data:application/octet-stream;base64,)" +
                      base64(std::string(12, '\0')) + R"("}],
        "bufferViews": [{"buffer": 0, "byteLength": 12}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]})";
    expect_error(dir.write("short_accessor.gltf", bad), "past the end");
}

TEST(MeshErrors, AssimpInvalidModelsNeverCrash) {
    // assimp's own collection of broken files: every one is an ov9d::Error naming it, or loads
    // with a warning.
    const std::filesystem::path folder = std::string(OV9D_TEST_DATA) + "/assimp_invalid";
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string path = entry.path().string();
        SCOPED_TRACE(path);
        ++files;
        LogCapture log;
        try {
            const Mesh mesh = load_mesh(path);
            EXPECT_FALSE(log.lines.empty()) << "loaded without a word";
            EXPECT_FALSE(mesh.triangles.empty());
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), path);
            EXPECT_FALSE(e.reason().empty());
        }
    }
    EXPECT_GE(files, 15);
}

TEST(MeshErrors, OutOfMemoryOffIsAnError) {
    const std::string path = std::string(OV9D_TEST_DATA) + "/assimp_invalid/OutOfMemory.off";
    expect_error(path, "header declares");
}

}  // namespace
}  // namespace ov9d
