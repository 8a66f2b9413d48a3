#include "ov9d/mesh/bop_ply.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <assimp/material.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>

#include "mesh_test_util.h"
#include "ov9d/core/error.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/texture_image.h"

namespace ov9d {
namespace {

using test::mesh_data;
using test::TempDir;

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string header_of(const std::string& bytes) {
    const std::size_t end = bytes.find("end_header\n");
    return end == std::string::npos ? "" : bytes.substr(0, end + 11);
}

std::size_t element_count(const std::string& header, const std::string& element) {
    const std::string key = "element " + element + " ";
    const std::size_t at = header.find(key);
    return at == std::string::npos ? 0 : std::stoul(header.substr(at + key.size()));
}

std::vector<std::string> folder_listing(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(Ply, TexturedRoundTripThroughAssimp) {
    TempDir dir;
    const Model model = canonicalize(load_mesh(mesh_data("fuze.obj")), 1000.0);
    const std::string path = dir.file("obj_000001.ply");
    write_bop_ply(model, path);

    // Only the two finished files: no temporaries left behind.
    EXPECT_EQ(folder_listing(dir.path()),
              (std::vector<std::string>{"obj_000001.ply", "obj_000001.png"}));

    const std::string bytes = read_all(path);
    const std::string header = header_of(bytes);
    ASSERT_FALSE(header.empty());
    EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
    EXPECT_NE(header.find("comment TextureFile obj_000001.png\n"), std::string::npos);
    EXPECT_NE(header.find("property float x\nproperty float y\nproperty float z\n"
                          "property float nx\nproperty float ny\nproperty float nz\n"
                          "property float texture_u\nproperty float texture_v\n"),
              std::string::npos);
    EXPECT_NE(header.find("property list uchar int vertex_indices\n"), std::string::npos);
    const std::size_t vertices = element_count(header, "vertex");
    const std::size_t faces = element_count(header, "face");
    EXPECT_EQ(faces, model.mesh.triangles.size());
    EXPECT_GE(vertices, model.mesh.positions.size());  // split at uv and normal seams
    EXPECT_EQ(bytes.size(), header.size() + vertices * 32 + faces * 13);

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    ASSERT_EQ(scene->mNumMeshes, 1u);
    const aiMesh& back = *scene->mMeshes[0];
    EXPECT_EQ(back.mNumFaces, faces);
    ASSERT_TRUE(back.HasTextureCoords(0));

    // Positions: every vertex is one of the model's, and the bbox is the model's.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
    for (unsigned v = 0; v < back.mNumVertices; ++v) {
        const Eigen::Vector3d p(back.mVertices[v].x, back.mVertices[v].y, back.mVertices[v].z);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    EXPECT_TRUE((hi - lo).isApprox(model.info.bbox_size_mm, 1e-6));
    EXPECT_TRUE(lo.isApprox(model.info.bbox_min_mm, 1e-4));

    // Texture coordinates, OpenGL's way (v = 0 at the bottom row): looking them up in the PNG
    // written beside gives the texel the model's own uvs give in its texture.
    std::string why;
    const auto png = read_texture_file(dir.file("obj_000001.png"), &why);
    ASSERT_TRUE(png) << why;
    const Texture& original = model.mesh.textures[0];
    EXPECT_EQ(png->width, original.width);
    EXPECT_EQ(png->height, original.height);
    EXPECT_EQ(png->texels, original.texels);
    std::size_t checked = 0;
    for (unsigned f = 0; f < back.mNumFaces; f += 7) {
        for (int k = 0; k < 3; ++k) {
            const unsigned v = back.mFaces[f].mIndices[k];
            const aiVector3D& t = back.mTextureCoords[0][v];
            const Eigen::Vector2f ply_uv(t.x, 1.0f - t.y);
            EXPECT_EQ(texel_nearest(*png, ply_uv),
                      texel_nearest(original, model.mesh.corner_uvs[3 * f + k]));
            ++checked;
        }
    }
    EXPECT_GT(checked, 100u);
}

TEST(Ply, LoadsBackAsTheSameModel) {
    TempDir dir;
    const Model model = canonicalize(load_mesh(mesh_data("fuze.obj")), 1000.0);
    write_bop_ply(model, dir.file("obj_000007.ply"));
    const Model again = canonicalize(load_mesh(dir.file("obj_000007.ply")), 1.0);
    EXPECT_TRUE(again.info.bbox_size_mm.isApprox(model.info.bbox_size_mm, 1e-6));
    EXPECT_NEAR(again.info.diameter_mm, model.info.diameter_mm, 1e-6 * model.info.diameter_mm);
    EXPECT_EQ(again.mesh.triangles.size(), model.mesh.triangles.size());
    EXPECT_EQ(again.mesh.positions.size(), model.mesh.positions.size());  // welded back
    // The uvs come back as they went in (the PLY stores 1 - v, the loader undoes it).
    ASSERT_TRUE(again.mesh.has_uvs());
    for (std::size_t c = 0; c < 30; ++c)
        EXPECT_TRUE(again.mesh.corner_uvs[c].isApprox(model.mesh.corner_uvs[c], 1e-6f)) << c;
}

TEST(Ply, VerticesSplitWhereCornerAttributesDiffer) {
    // A cube with flat faces: 8 positions, but each corner carries three different normals.
    const Model model = canonicalize(load_mesh(mesh_data("BoxTextured.glb")), 1000.0);
    ASSERT_EQ(model.mesh.positions.size(), 8u);
    TempDir dir;
    write_bop_ply(model, dir.file("box.ply"));
    const std::string header = header_of(read_all(dir.file("box.ply")));
    EXPECT_EQ(element_count(header, "vertex"), 24u);
    EXPECT_EQ(element_count(header, "face"), 12u);
    EXPECT_NE(header.find("comment TextureFile box.png"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir.file("box.png")));
}

TEST(Ply, UntexturedMeshWithoutNormals) {
    // The bunny has neither normals nor uvs: the PLY gets smooth unit normals and no texture.
    const Model model = canonicalize(load_mesh(mesh_data("bunny.ply")), 1000.0);
    TempDir dir;
    const std::string path = dir.file("obj_000002.ply");
    write_bop_ply(model, path);
    EXPECT_EQ(folder_listing(dir.path()), (std::vector<std::string>{"obj_000002.ply"}));
    const std::string bytes = read_all(path);
    const std::string header = header_of(bytes);
    EXPECT_EQ(header.find("TextureFile"), std::string::npos);
    EXPECT_EQ(header.find("texture_u"), std::string::npos);
    const std::size_t vertices = element_count(header, "vertex");
    EXPECT_EQ(vertices, model.mesh.positions.size());  // one normal per position: no split
    ASSERT_EQ(bytes.size(), header.size() + vertices * 24 + model.mesh.triangles.size() * 13);
    for (std::size_t v = 0; v < vertices; v += 97) {
        float n[3];
        std::memcpy(n, bytes.data() + header.size() + v * 24 + 12, sizeof n);
        EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-5);
    }
}

TEST(Ply, RewritingReplacesTheFileWhole) {
    TempDir dir;
    const std::string path = dir.file("obj_000003.ply");
    write_bop_ply(canonicalize(load_mesh(mesh_data("teapot.stl")), 1.0), path);
    const std::size_t teapot_size = std::filesystem::file_size(path);
    write_bop_ply(canonicalize(load_mesh(mesh_data("cylinder.stl")), 1.0), path);
    EXPECT_NE(std::filesystem::file_size(path), teapot_size);
    EXPECT_EQ(folder_listing(dir.path()), (std::vector<std::string>{"obj_000003.ply"}));
    EXPECT_EQ(load_mesh(path).triangles.size(), 416u);
}

TEST(Ply, UnwritableFolderIsAnError) {
    TempDir dir;
    const Model model = canonicalize(load_mesh(mesh_data("cylinder.stl")), 1.0);
    EXPECT_THROW(write_bop_ply(model, dir.file("no/such/folder/obj.ply")), Error);
    Model empty;
    EXPECT_THROW(write_bop_ply(empty, dir.file("empty.ply")), Error);
}

}  // namespace
}  // namespace ov9d
