// Grazing hits: where Embree's float test meets a surface that the double-precision refinement
// misses, both passes keep Embree's hit, so the GT and the RGB see the same surface.
#include <gtest/gtest.h>

#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/path_tracer.h"
#include "ov9d/render/shape_bvh.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

TEST(GrazingHit, RejectedTriangleRefinementKeepsEmbreesHit) {
    EmbreeDevice device;
    const Mesh square = test::square_mesh(100);  // z = 0, triangle 0 = corners 0, 1, 2
    const ShapeBvh shape(device, square);
    // The plane lies behind this ray's origin in double precision; Embree said t = 2.5.
    const Vec3 o(10, -20, 1), d(0, 0, 1);
    const SurfaceHit hit = shape.refine_hit(o, d, 0, 0.25f, 0.5f, 2.5);
    EXPECT_FALSE(hit.refined);
    EXPECT_EQ(hit.t, 2.5);
    EXPECT_EQ(hit.p_model, Vec3(10, -20, 3.5));
    EXPECT_EQ(hit.ng_model, Vec3(0, 0, 1));
    // UVs from Embree's barycentrics: 0.25 · uv0 + 0.25 · uv1 + 0.5 · uv2.
    EXPECT_FLOAT_EQ(hit.uv.x(), 0.25f * 0 + 0.25f * 1 + 0.5f * 1);
    EXPECT_FLOAT_EQ(hit.uv.y(), 0.25f * 1 + 0.25f * 1 + 0.5f * 0);

    // A ray the double test accepts is refined: the exact plane distance, whatever the hint.
    const SurfaceHit exact = shape.refine_hit(Vec3(10, -20, 7), Vec3(0, 0, -2), 0, 0, 0, 3.0);
    EXPECT_TRUE(exact.refined);
    EXPECT_EQ(exact.t, 3.5);
    EXPECT_EQ(exact.p_model, Vec3(10, -20, 0));
}

TEST(GrazingHit, RejectedSphereRefinementKeepsEmbreesHit) {
    EmbreeDevice device;
    const ShapeBvh sphere(device, 10.0, Material{});
    // Passes 11 mm from the centre: a miss in double precision; Embree said t = 100.
    const SurfaceHit hit = sphere.refine_hit(Vec3(11, 0, -100), Vec3(0, 0, 1), 0, 0, 0, 100.0);
    EXPECT_FALSE(hit.refined);
    EXPECT_EQ(hit.t, 100.0);
    EXPECT_EQ(hit.p_model, Vec3(11, 0, 0));
    EXPECT_EQ(hit.ng_model, Vec3(1, 0, 0));
}

// A sphere whose radius in double is just below 60 mm while Embree stores it as the float
// 60 mm, centred 60 mm off the optical axis: the axis ray touches Embree's sphere and misses
// the double one by 1e-7 mm.
constexpr double kRadius = 60.0 - 1e-7;
const Vec3 kCentre(60, 0, 400);

// A 1×1 camera looking down the optical axis; `focal` makes the pixel as narrow as wanted, and
// `cx` 0.5 puts the axis through its centre, 0 on its edge.
Camera axis_camera(double focal, double cx) {
    Camera cam;
    cam.width = cam.height = 1;
    cam.K << focal, 0, cx, 0, focal, 0.5, 0, 0, 1;
    return cam;
}

TEST(GrazingHit, AGrazeBothPassesSeeTheSame) {
    ASSERT_EQ(float(kRadius), 60.0f);
    ASSERT_LT(test::ray_sphere(Vec3::Zero(), Vec3::UnitZ(), kCentre, kRadius), 0);
    EmbreeDevice device;
    Material glowing;
    glowing.emission = Eigen::Vector3f(1, 1, 1);
    const ShapeBvh sphere(device, kRadius, glowing);
    const FrameScene scene(device, {{&sphere, {Mat3::Identity(), kCentre}, false}});
    // The refinement does reject this ray (else the test shows nothing).
    ASSERT_FALSE(sphere.refine_hit(-kCentre, Vec3::UnitZ(), 0, 0, 0, 400.0).refined);

    // GT: Embree's hit, 400 mm away where the axis touches the sphere.
    const GtImages gt = render_gt(scene, axis_camera(1000, 0.5));
    EXPECT_NEAR(gt.depth_mm[0], 400.0f, 1e-3);
    EXPECT_EQ(gt.gt_index[0], 0);
    EXPECT_EQ(gt.objects[0].visible[0], 1);
    EXPECT_EQ(gt.objects[0].px_count_visib, 1);
    EXPECT_NEAR(gt.normal_cam[0].x(), -1.0f, 1e-6);  // at the sphere's −x pole

    // RGB: the pixel is so narrow (1e-12 rad) that every jittered ray is the same graze, if it
    // leans towards the sphere (cx = 0; Embree's float test misses rays leaning away). Each
    // sample sees the emission, 1, at its first hit, and nothing else (black environment, no
    // lights); a path ended at the graze would see 0.
    const Environment black(Rgb::Zero());
    RenderSettings settings;
    settings.spp = 8;
    // The sphere's double-precision box does not reach the axis, so render_rgb would skip the
    // pixel as uncovered: a scenery sphere behind the camera (its box reaches behind it) makes
    // every pixel covered, and camera rays cannot meet it.
    const ShapeBvh behind(device, 1.0, Material{});
    const FrameScene traced(device, {{&sphere, {Mat3::Identity(), kCentre}, false},
                                     {&behind, {Mat3::Identity(), Vec3(0, 0, -100)}, true}});
    const LightSet lights(traced, {}, black);
    const RgbImage rgb =
        render_rgb(traced, axis_camera(1e12, 0.0), lights, black, Background{}, settings);
    EXPECT_EQ(rgb.linear[0], Rgb(1, 1, 1));
    EXPECT_EQ(rgb.dropped_samples, 0);
}

}  // namespace
}  // namespace ov9d
