#include "ov9d/generate/room.h"

#include <array>
#include <optional>

#include "ov9d/core/error.h"
#include "ov9d/generate/procedural_texture.h"
#include "ov9d/mesh/texture_image.h"

namespace ov9d {

namespace {

// A mesh built face by face, its positions welded (Mesh keeps exact duplicates welded).
class FaceBuilder {
  public:
    explicit FaceBuilder(Mesh* mesh) : mesh_(mesh) {}

    // A quad given counter-clockwise as seen from the side its normal faces, with its corners'
    // UVs: triangles (0, 1, 2) and (0, 2, 3).
    void quad(const std::array<Vec3, 4>& p, const std::array<Eigen::Vector2f, 4>& uv) {
        std::array<int, 4> index;
        for (size_t i = 0; i < 4; ++i) index[i] = position(p[i]);
        for (const std::array<size_t, 3>& t : {std::array<size_t, 3>{0, 1, 2}, {0, 2, 3}}) {
            mesh_->triangles.emplace_back(index[t[0]], index[t[1]], index[t[2]]);
            for (size_t k : t) mesh_->corner_uvs.push_back(uv[k]);
            mesh_->triangle_materials.push_back(0);
        }
    }

  private:
    int position(const Vec3& p) {
        const Eigen::Vector3f f = p.cast<float>();
        for (size_t i = 0; i < mesh_->positions.size(); ++i)
            if (mesh_->positions[i] == f) return int(i);
        mesh_->positions.push_back(f);
        return int(mesh_->positions.size()) - 1;
    }

    Mesh* mesh_;
};

Eigen::Vector2f uv_of(double u_mm, double v_mm, double tile_mm) {
    return Eigen::Vector2f(float(u_mm / tile_mm), float(v_mm / tile_mm));
}

// The wall whose inward normal is `inward` (horizontal, unit), seen from inside: u runs to the
// viewer's right, v down from the wall's top.
void add_wall(FaceBuilder& faces, const RoomRecipe& room, const Vec3& inward) {
    const double h = room.half_size_mm(), height = room.wall_height_mm;
    const double tile = room.texture_tile_mm;
    const Vec3 right = (-inward).cross(Vec3::UnitZ());
    const Vec3 bottom_left = -h * inward - h * right;
    const Vec3 bottom_right = -h * inward + h * right;
    const Vec3 up = height * Vec3::UnitZ();
    faces.quad({bottom_left, bottom_right, bottom_right + up, bottom_left + up},
               {uv_of(0, height, tile), uv_of(2 * h, height, tile), uv_of(2 * h, 0, tile),
                uv_of(0, 0, tile)});
}

}  // namespace

Mesh room_mesh(const RoomRecipe& room, Texture texture) {
    Mesh mesh;
    mesh.source = "room";
    FaceBuilder faces(&mesh);
    const double h = room.half_size_mm(), tile = room.texture_tile_mm;
    // The floor, seen from above: u along +x, v along −y.
    faces.quad({Vec3(-h, -h, 0), Vec3(h, -h, 0), Vec3(h, h, 0), Vec3(-h, h, 0)},
               {uv_of(0, 2 * h, tile), uv_of(2 * h, 2 * h, tile), uv_of(2 * h, 0, tile),
                uv_of(0, 0, tile)});
    for (const Vec3& inward : {Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(1, 0, 0)})
        add_wall(faces, room, inward);
    Material m;
    m.name = "room";
    m.specular_weight = 0;  // Lambertian: the texture is all there is to the surface
    m.base_color_texture = 0;
    texture.wrap_u = texture.wrap_v = TextureWrap::Repeat;
    mesh.textures = {std::move(texture)};
    mesh.materials = {m};
    return mesh;
}

Mesh ceiling_light_mesh(const CeilingLightRecipe& ceiling, const Vec3& radiance) {
    if (!radiance.allFinite() || radiance.minCoeff() < 0)
        throw Error("ceiling light", "radiance must be finite and not negative");
    Mesh mesh;
    mesh.source = "ceiling light";
    FaceBuilder faces(&mesh);
    const double a = 0.5 * ceiling.size_mm, z = ceiling.height_mm;
    // Counter-clockwise seen from below: the normal points down, at the room.
    faces.quad({Vec3(-a, -a, z), Vec3(-a, a, z), Vec3(a, a, z), Vec3(a, -a, z)},
               {Eigen::Vector2f(0, 0), Eigen::Vector2f(0, 1), Eigen::Vector2f(1, 1),
                Eigen::Vector2f(1, 0)});
    Material m;
    m.name = "ceiling light";
    m.base_color_factor = Eigen::Vector4f(0, 0, 0, 1);
    m.specular_weight = 0;
    m.emission = radiance.cast<float>();
    mesh.materials = {m};
    return mesh;
}

Texture room_texture(const RoomTexture& choice, const std::vector<std::string>& folder_images) {
    if (!choice.from_folder()) return procedural_texture(choice.procedural);
    if (choice.image >= int(folder_images.size()))
        throw Error("room texture", "image " + std::to_string(choice.image) + " of a folder of " +
                                        std::to_string(folder_images.size()));
    const std::string& path = folder_images[size_t(choice.image)];
    std::string why;
    std::optional<Texture> texture = read_texture_file(path, &why);
    if (!texture) throw Error(path, "room texture: " + why);
    return std::move(*texture);
}

}  // namespace ov9d
