// Meshes and settings that are legal but nasty: every output stays finite; what cannot be
// rendered is an ov9d::Error.
#include <cmath>

#include <gtest/gtest.h>

#include "ov9d/core/error.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/path_tracer.h"
#include "ov9d/render/shape_bvh.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

void expect_all_finite(const GtImages& gt, const RgbImage& rgb) {
    for (float d : gt.depth_mm) ASSERT_TRUE(std::isfinite(d));
    for (const auto& n : gt.nocs) ASSERT_TRUE(n.allFinite());
    for (const auto& n : gt.normal_cam) ASSERT_TRUE(n.allFinite());
    for (const Rgb& c : rgb.linear) ASSERT_TRUE(c.allFinite());
}

const Mat3 kTilt = axis_angle(Vec3(1, 1, 0), 0.5);

void render_both(const Mesh& mesh, GtImages* gt, RgbImage* rgb,
                 const Vec3& position = Vec3(0, 0, 3000)) {
    EmbreeDevice device;
    ShapeBvh shape(device, mesh);
    FrameScene scene(device, {{&shape, {kTilt, position}, false}});
    const Environment env(Rgb(0.5f, 0.5f, 0.5f));
    const LightSet lights(scene, {{Vec3(0, -500, 1000), Rgb(1e6, 1e6, 1e6)}}, env);
    const Camera cam = test::small_camera(64, 48);
    RenderSettings settings;
    settings.spp = 4;
    *gt = render_gt(scene, cam);
    *rgb = render_rgb(scene, cam, lights, env, Background{}, settings);
    EXPECT_EQ(rgb->dropped_samples, 0);
}

TEST(RenderBadInput, DegenerateTrianglesAndZeroAreaUvsStayFinite) {
    Mesh m = test::square_mesh(2000);
    // A zero-area triangle (repeated vertex), a collinear one, all UVs on one point, and a
    // normal map over them.
    m.positions.push_back({0, 0, 0});
    m.triangles.push_back({0, 0, 1});
    m.triangles.push_back({0, 1, 4});  // 4 = origin: collinear with 0 and 1? not exactly
    m.positions.push_back({1000, -1000, 0});
    m.triangles.push_back({1, 5, 1});
    m.corner_uvs.assign(3 * m.triangles.size(), Eigen::Vector2f(0.5f, 0.5f));
    m.triangle_materials.assign(m.triangles.size(), 0);
    Texture normal_map;
    normal_map.width = normal_map.height = 1;
    normal_map.channels = 3;
    normal_map.texels = {128, 128, 255};
    m.textures.push_back(normal_map);
    m.materials[0].normal_texture = 0;
    m.materials[0].base_color_texture = 7;  // no such texture: untextured
    GtImages gt;
    RgbImage rgb;
    render_both(m, &gt, &rgb);
    expect_all_finite(gt, rgb);
    int hits = 0;
    for (int g : gt.gt_index) hits += g == 0;
    EXPECT_GT(hits, 100);
}

TEST(RenderBadInput, HugeAndTinyCoordinatesStayFinite) {
    // A micrometre square 300 mm away, 3·10⁵ times its size: centred on the ray through the
    // centre of pixel (40, 20), so that pixel alone sees it (a pixel spans 1.1 mm there),
    // exactly at depth 300 mm (the ray meets its plane at its centre, whatever the tilt).
    const Camera cam = test::small_camera(64, 48);
    const int x0 = 40, y0 = 20;
    const Vec3 centre = 300.0 * camera_ray_dir(cam, x0 + 0.5, y0 + 0.5);
    Mesh m = test::square_mesh(1e-3);
    GtImages gt;
    RgbImage rgb;
    render_both(m, &gt, &rgb, centre);
    expect_all_finite(gt, rgb);
    for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x) {
            const size_t p = gt.pixel(x, y);
            const bool seen = x == x0 && y == y0;
            ASSERT_EQ(gt.gt_index[p], seen ? 0 : -1) << x << "," << y;
            ASSERT_EQ(gt.objects[0].amodal[p], seen ? 1 : 0) << x << "," << y;
            ASSERT_EQ(gt.objects[0].visible[p], seen ? 1 : 0) << x << "," << y;
        }
    const size_t p = gt.pixel(x0, y0);
    EXPECT_FLOAT_EQ(gt.depth_mm[p], 300.0f);
    EXPECT_NEAR(gt.normal_cam[p].cast<double>().dot(kTilt.col(2)), -1.0, 1e-6);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(gt.nocs[p][k], 0.5f, 1e-6);  // the bbox centre
    EXPECT_EQ(gt.objects[0].px_count_all, 1);
    EXPECT_EQ(gt.objects[0].px_count_visib, 1);

    Mesh big = test::square_mesh(1e7);
    render_both(big, &gt, &rgb);
    expect_all_finite(gt, rgb);
}

TEST(RenderBadInput, NonFiniteVerticesAndBadIndicesAreErrors) {
    EmbreeDevice device;
    Mesh nan_mesh = test::square_mesh(10);
    nan_mesh.positions[2].x() = NAN;
    EXPECT_THROW(ShapeBvh(device, nan_mesh), Error);
    Mesh bad_index = test::square_mesh(10);
    bad_index.triangles[1][2] = 99;
    EXPECT_THROW(ShapeBvh(device, bad_index), Error);
    Mesh empty;
    empty.source = "empty.obj";
    try {
        ShapeBvh shape(device, empty);
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "empty.obj");
    }
    EXPECT_THROW(ShapeBvh(device, -1.0, Material{}), Error);
}

TEST(RenderBadInput, BadSettingsAndCamerasAreErrors) {
    EmbreeDevice device;
    ShapeBvh sphere(device, 10.0, Material{});
    FrameScene scene(device, {{&sphere, {Mat3::Identity(), Vec3(0, 0, 100)}, false}});
    const Environment env(Rgb(1, 1, 1));
    const LightSet lights(scene, {}, env);
    Camera cam = test::small_camera();
    RenderSettings settings;
    settings.spp = 0;
    EXPECT_THROW(render_rgb(scene, cam, lights, env, Background{}, settings), Error);
    settings.spp = 1;
    cam.K(1, 1) = -5;
    EXPECT_THROW(render_rgb(scene, cam, lights, env, Background{}, settings), Error);
    cam = test::small_camera();
    Background image_bg;
    image_bg.kind = Background::Kind::Image;  // no image
    EXPECT_THROW(render_rgb(scene, cam, lights, env, image_bg, settings), Error);
    std::vector<RigidTransform> moved{{Mat3::Identity(), Vec3(0, 0, INFINITY)}};
    EXPECT_THROW(scene.set_transforms(moved), Error);
}

}  // namespace
}  // namespace ov9d
