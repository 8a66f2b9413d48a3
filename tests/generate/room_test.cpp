// The room as meshes (floor and walls facing in, UVs repeating the texture every tile, the
// ceiling panel facing down with the drawn emission), the scene's texture from a folder or
// procedural, and a rendered frame of it: the depth of the floor is the plane's, its pixels show
// the checker texture, and the ceiling panel alone lights it as its form factor says.
#include "ov9d/generate/room.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "../io/io_test_util.h"
#include "ov9d/core/error.h"
#include "ov9d/generate/procedural_texture.h"
#include "ov9d/mesh/texture_image.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/render/shape_bvh.h"
#include "ov9d/scene/look_at.h"

namespace ov9d {
namespace {

MultiRecipe default_recipe() {
    return parse_multi_recipe(parse_json("{}", "r.json"), "r.json");
}

// A texture of one texel.
Texture flat_texture(std::uint8_t srgb) {
    Texture t;
    t.source = "flat";
    t.width = t.height = 1;
    t.channels = 3;
    t.texels = {srgb, srgb, srgb};
    return t;
}

Vec3 corner(const Mesh& m, int triangle, int k) {
    return m.positions[size_t(m.triangles[size_t(triangle)][k])].cast<double>();
}

Vec3 normal_of(const Mesh& m, int triangle) {
    const Vec3 a = corner(m, triangle, 0), b = corner(m, triangle, 1), c = corner(m, triangle, 2);
    return (b - a).cross(c - a).normalized();
}

TEST(Room, FloorAndWallsFaceInside) {
    const RoomRecipe room = default_recipe().room;
    const Mesh mesh = room_mesh(room, flat_texture(128));
    ASSERT_EQ(mesh.triangles.size(), 10u);
    EXPECT_EQ(mesh.positions.size(), 8u);  // welded: the floor's corners are the walls'
    ASSERT_EQ(mesh.corner_uvs.size(), 30u);
    ASSERT_EQ(mesh.triangle_materials.size(), 10u);
    EXPECT_TRUE(mesh.textured());
    EXPECT_EQ(mesh.materials[0].specular_weight, 0.0f);
    const Vec3 inside(0, 0, 2000);
    int floor_triangles = 0;
    for (int t = 0; t < 10; ++t) {
        const Vec3 centroid = (corner(mesh, t, 0) + corner(mesh, t, 1) + corner(mesh, t, 2)) / 3;
        const Vec3 n = normal_of(mesh, t);
        EXPECT_GT(n.dot(inside - centroid), 0) << t;
        // Each face is axis-aligned: floor up, walls horizontal.
        EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-12) << t;
        floor_triangles += n.z() > 0.5;
        for (int k = 0; k < 3; ++k) {
            const Vec3 p = corner(mesh, t, k);
            EXPECT_LE(p.head<2>().cwiseAbs().maxCoeff(), 2000);
            EXPECT_GE(p.z(), 0);
            EXPECT_LE(p.z(), 4000);
        }
    }
    EXPECT_EQ(floor_triangles, 2);
    // The floor's UVs: 4 repeats of 1000 mm along x, v running towards −y.
    const auto uv_at = [&](int t, int k) { return mesh.corner_uvs[size_t(t * 3 + k)]; };
    for (int t = 0; t < 2; ++t)
        for (int k = 0; k < 3; ++k) {
            const Vec3 p = corner(mesh, t, k);
            EXPECT_FLOAT_EQ(uv_at(t, k).x(), float((p.x() + 2000) / 1000));
            EXPECT_FLOAT_EQ(uv_at(t, k).y(), float((2000 - p.y()) / 1000));
        }
    // The walls: v = 0 at their top (the image upright), 4 at the floor.
    for (int t = 2; t < 10; ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_FLOAT_EQ(uv_at(t, k).y(), float((4000 - corner(mesh, t, k).z()) / 1000));

    // Another room: its size and tile.
    RoomRecipe small = room;
    small.floor_size_mm = 1000;
    small.wall_height_mm = 300;
    small.texture_tile_mm = 250;
    const Mesh m2 = room_mesh(small, flat_texture(10));
    float u_max = 0, v_max = 0;
    for (const auto& uv : m2.corner_uvs)
        u_max = std::max(u_max, uv.x()), v_max = std::max(v_max, uv.y());
    EXPECT_FLOAT_EQ(u_max, 4);
    EXPECT_FLOAT_EQ(v_max, 4);
}

TEST(Room, CeilingPanelFacesDownWithItsEmission) {
    const CeilingLightRecipe ceiling = default_recipe().lights.ceiling;
    const Mesh panel = ceiling_light_mesh(ceiling, Vec3(4, 3, 2));
    ASSERT_EQ(panel.triangles.size(), 2u);
    double area = 0;
    for (int t = 0; t < 2; ++t) {
        EXPECT_TRUE(normal_of(panel, t).isApprox(-Vec3::UnitZ(), 1e-12));
        const Vec3 a = corner(panel, t, 0), b = corner(panel, t, 1), c = corner(panel, t, 2);
        area += 0.5 * (b - a).cross(c - a).norm();
        EXPECT_EQ(a.z(), 10000);
    }
    EXPECT_DOUBLE_EQ(area, 6000.0 * 6000.0);
    EXPECT_EQ(panel.materials[0].emission, Eigen::Vector3f(4, 3, 2));
    EXPECT_EQ(panel.materials[0].base_color_factor.head<3>(), Eigen::Vector3f::Zero());
    EXPECT_THROW(ceiling_light_mesh(ceiling, Vec3(1, -1, 1)), Error);
}

TEST(Room, TextureComesFromTheFolderOrIsMade) {
    io_test::TempDir dir;
    Texture small = flat_texture(200);
    small.width = 2;
    small.texels = {1, 2, 3, 4, 5, 6};
    write_texture_png(small, dir / "a.png");
    io_test::put_file(dir / "b.png", "not a png");
    RoomTexture choice;
    choice.image = 0;
    const Texture loaded = room_texture(choice, {dir / "a.png", dir / "b.png"});
    EXPECT_EQ(loaded.width, 2);
    EXPECT_EQ(loaded.texels, small.texels);
    choice.image = 1;
    try {
        room_texture(choice, {dir / "a.png", dir / "b.png"});
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "b.png");
    }
    choice.image = 2;
    EXPECT_THROW(room_texture(choice, {dir / "a.png"}), Error);

    const MultiScene scene = sample_multi_scene(default_recipe(), 10, 0, 3, 4);
    EXPECT_EQ(room_texture(scene.room_texture, {}).texels,
              procedural_texture(scene.room_texture.procedural).texels);
}

// A camera inside the room looking down at the floor; the room and the panel as scenery.
struct RoomShot {
    Camera camera;
    FrameImages images;
};

RoomShot render_room(const Texture& floor_texture, const Vec3& panel_radiance, int spp) {
    const MultiRecipe recipe = default_recipe();
    EmbreeDevice device;
    const Mesh room = room_mesh(recipe.room, floor_texture);
    const Mesh panel = ceiling_light_mesh(recipe.lights.ceiling, panel_radiance);
    const ShapeBvh room_shape(device, room), panel_shape(device, panel);
    RoomShot shot;
    shot.camera = ycbv_camera();
    shot.camera.K.row(0) /= 4;
    shot.camera.K.row(1) /= 4;
    shot.camera.width = 160;
    shot.camera.height = 120;
    shot.camera.cam_from_world =
        cam_from_world_look_at(Vec3(0, -1200, 1000), Vec3::Zero(), Vec3::UnitZ());
    const RigidTransform& cam_from_world = shot.camera.cam_from_world;
    FrameSetup setup;
    setup.instances = {{&room_shape, cam_from_world, true}, {&panel_shape, cam_from_world, true}};
    const Environment black;
    setup.environment = &black;
    setup.background.kind = Background::Kind::Constant;
    RenderSettings settings;
    settings.spp = spp;
    settings.max_depth = 2;  // direct light only: the walls' bounce light stays out
    shot.images = render_frame(device, setup, shot.camera, settings);
    return shot;
}

// Where the ray through the centre of pixel (x, y) meets the floor z = 0, and its depth.
struct FloorHit {
    Vec3 p_world;
    double depth_mm;
};

FloorHit floor_hit(const Camera& camera, int x, int y) {
    const Vec3 dir_cam((x + 0.5 - camera.cx()) / camera.fx(), (y + 0.5 - camera.cy()) / camera.fy(),
                       1.0);
    const RigidTransform world_from_cam = camera.cam_from_world.inverse();
    const Vec3 eye = world_from_cam.t, dir = world_from_cam.R * dir_cam;
    const double t = -eye.z() / dir.z();
    return {eye + t * dir, t};  // dir_cam.z = 1: t is the depth
}

// Irradiance under a corner of a Lambertian rectangle of radiance L (sides a, b, height h).
double corner_irradiance(double L, double a, double b, double h) {
    const double ra = std::sqrt(a * a + h * h), rb = std::sqrt(b * b + h * h);
    return 0.5 * L * (a / ra * std::atan(b / ra) + b / rb * std::atan(a / rb));
}

TEST(RoomRender, FloorDepthIsThePlanesAndThePanelLightsIt) {
    const std::uint8_t grey = 188;
    const RoomShot shot = render_room(flat_texture(grey), Vec3(4.5, 4.5, 4.5), 64);
    const int w = shot.camera.width;
    for (const auto& [x, y] : {std::pair{80, 60}, {10, 110}, {150, 100}, {40, 70}, {120, 80}}) {
        const FloorHit hit = floor_hit(shot.camera, x, y);
        ASSERT_LT(hit.p_world.head<2>().cwiseAbs().maxCoeff(), 2000);  // on the floor
        EXPECT_NEAR(shot.images.depth_mm[size_t(y * w + x)], hit.depth_mm, 1e-3 * hit.depth_mm)
            << x << ", " << y;
    }
    // The floor near its centre: albedo × irradiance / π, the irradiance the panel's form factor
    // gives (the walls hide none of it from there).
    const double albedo = srgb8_to_linear(grey);
    const double E = 4 * corner_irradiance(4.5, 3000, 3000, 10000);
    double sum = 0;
    int n = 0;
    for (int y = 50; y < 70; ++y)
        for (int x = 70; x < 90; ++x) {
            ASSERT_LT(floor_hit(shot.camera, x, y).p_world.norm(), 300);
            sum += shot.images.rgb_linear.linear[size_t(y * w + x)].x();
            ++n;
        }
    EXPECT_NEAR(sum / n, albedo * E / M_PI, 0.02 * albedo * E / M_PI);
    // Every floor pixel is lit, and the 8-bit image shows it.
    int dark = 0;
    for (size_t p = 0; p < shot.images.rgb8.pixels.size(); p += 3)
        dark += shot.images.rgb8.pixels[p] < 20;
    EXPECT_EQ(dark, 0);

    // No emission, no light.
    const RoomShot unlit = render_room(flat_texture(grey), Vec3::Zero(), 4);
    for (const Rgb& c : unlit.images.rgb_linear.linear) ASSERT_EQ(c.maxCoeff(), 0.0f);
}

TEST(RoomRender, FloorShowsTheTexture) {
    // A checker of 2 × 2 squares per 1000 mm tile: 500 mm squares, linear albedo 0.1 and 0.6.
    ProceduralTextureParams p;
    p.kind = ProceduralKind::Checker;
    p.period = 2;
    p.size_px = 256;
    p.color_a = Vec3::Constant(0.1);
    p.color_b = Vec3::Constant(0.6);
    const RoomShot shot = render_room(procedural_texture(p), Vec3(4.5, 4.5, 4.5), 16);
    double sum[2] = {0, 0};
    int count[2] = {0, 0};
    for (int y = 0; y < shot.camera.height; ++y)
        for (int x = 0; x < shot.camera.width; ++x) {
            const FloorHit hit = floor_hit(shot.camera, x, y);
            if (hit.p_world.head<2>().norm() > 900) continue;  // near the centre: E is flat
            // Texture coordinates as room_mesh lays them: u = (x + 2000) / 1000, v = (2000 −
            // y) / 1000; squares of half a tile.
            const double su = (hit.p_world.x() + 2000) / 500, sv = (2000 - hit.p_world.y()) / 500;
            const double margin = 0.06;  // keep a pixel's footprint inside one square
            if (su - std::floor(su) < margin || std::ceil(su) - su < margin ||
                sv - std::floor(sv) < margin || std::ceil(sv) - sv < margin)
                continue;
            const int square = (int(std::floor(su)) + int(std::floor(sv))) % 2;
            sum[square] += shot.images.rgb_linear.linear[size_t(y * shot.camera.width + x)].x();
            ++count[square];
        }
    ASSERT_GT(count[0], 200);
    ASSERT_GT(count[1], 200);
    // Square parity 0 holds colour_a, 1 colour_b: their radiances stand as their albedos.
    EXPECT_NEAR((sum[1] / count[1]) / (sum[0] / count[0]), 6.0, 0.2);
}

}  // namespace
}  // namespace ov9d
