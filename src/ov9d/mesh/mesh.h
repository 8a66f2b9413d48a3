// A triangle mesh as loaded from any format, with its materials and textures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ov9d {

// Texels as stored in the file (8-bit per channel, row 0 = top of the image as decoded by
// OpenImageIO). Colour textures are sRGB-encoded; the renderer decodes them.
// How lookups outside [0, 1] wrap (glTF sampler's wrapS / wrapT; repeat elsewhere).
enum class TextureWrap { Repeat, Clamp, Mirror };

struct Texture {
    std::string source;  // file path, or "<mesh>#image<N>" for embedded images
    TextureWrap wrap_u = TextureWrap::Repeat;
    TextureWrap wrap_v = TextureWrap::Repeat;
    int width = 0;
    int height = 0;
    int channels = 0;                  // 1..4
    std::vector<std::uint8_t> texels;  // width * height * channels, row-major
};

// glTF's metallic-roughness model; OBJ/MTL values are mapped onto it at load.
struct Material {
    std::string name;
    Eigen::Vector4f base_color_factor{1, 1, 1, 1};  // linear RGBA
    float metallic = 0.0f;
    float roughness = 1.0f;
    float specular_weight =
        1.0f;  // scales the specular lobe (KHR_materials_specular); 0 = Lambert only
    Eigen::Vector3f specular{0, 0, 0};  // MTL Ks (linear), kept for the renderer's mapping
    float shininess = 0.0f;             // MTL Ns
    Eigen::Vector3f emission{0, 0, 0};  // linear radiance scale
    int base_color_texture = -1;        // index into Mesh::textures, -1 = none
    int metallic_roughness_texture = -1;
    int normal_texture = -1;
};

// The length unit a file declares for its coordinates, as the importer found it.
struct MeshUnit {
    double mm_per_unit = 0;  // 0: the file declares none (OBJ, STL, PLY, OFF, ...)
    // Where the unit comes from ("glTF: metres by specification", "COLLADA <unit
    // meter=\"0.01\">"), or why there is none ("OBJ declares none").
    std::string source;
};

// Positions are in the mesh's own frame and unit until canonicalize() turns them into the model
// frame (mm, origin at the bounding-box centre). Attributes are per triangle corner
// (3 per triangle) so seams in UVs and normals survive without splitting vertices.
//
// UV convention, whatever the file: glTF's. u runs right, v runs down from the image's top row,
// so uv (0, 0) is the top-left corner of Texture's row 0 (the top row as OpenImageIO decodes it)
// and texel (x, y) = (u * width, v * height). glTF files are taken as stored; OBJ and every other
// assimp format store v = 0 at the image's bottom row (OpenGL's way) and are converted with
// v = 1 - v at load. BOP's PLY keeps OpenGL's way again (write_bop_ply converts back).
struct Mesh {
    std::string source;                           // the file it came from
    std::vector<Eigen::Vector3f> positions;       // exact duplicates welded; every one used
    std::vector<Eigen::Vector3i> triangles;       // indices into positions
    std::vector<Eigen::Vector2f> corner_uvs;      // 3 * triangles.size(), or empty; v down
    std::vector<Eigen::Vector3f> corner_normals;  // 3 * triangles.size(), or empty; unit
    std::vector<int> triangle_materials;          // triangles.size(), index into materials
    std::vector<Material> materials;              // at least one after loading
    std::vector<Texture> textures;
    MeshUnit unit;  // of `positions` as loaded: the file's own coordinates

    bool has_uvs() const { return !corner_uvs.empty(); }
    bool has_normals() const { return !corner_normals.empty(); }
    bool textured() const;  // some material has a base-colour texture that loaded
};

}  // namespace ov9d
