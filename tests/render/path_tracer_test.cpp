// The RGB pass: energy conservation (white furnace), determinism, convergence, no NaN.
#include "ov9d/render/path_tracer.h"

#include <tbb/global_control.h>

#include <cmath>

#include <gtest/gtest.h>

#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/shape_bvh.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

struct FurnaceResult {
    double mean = 0, max = 0, min = 1e9;
    int pixels = 0;
};

// A sphere filling the middle of the frame inside a uniform white environment.
FurnaceResult furnace(const Material& material, int spp) {
    EmbreeDevice device;
    ShapeBvh sphere(device, 100.0, material);
    FrameScene scene(device, {{&sphere, {Mat3::Identity(), Vec3(0, 0, 400)}, false}});
    Environment env(Rgb(1, 1, 1));
    LightSet lights(scene, {}, env);
    const Camera cam = test::small_camera(64, 48);
    RenderSettings settings;
    settings.spp = spp;
    settings.max_depth = 16;
    RgbImage img = render_rgb(scene, cam, lights, env, Background{}, settings);
    FurnaceResult r;
    for (const Rgb& c : img.linear) {
        for (int k = 0; k < 3; ++k) {
            r.mean += c[k];
            r.max = std::max(r.max, double(c[k]));
            r.min = std::min(r.min, double(c[k]));
        }
        ++r.pixels;
    }
    r.mean /= 3.0 * r.pixels;
    return r;
}

TEST(PathTracer, WhiteFurnaceLambertAlbedoOneIsOneEverywhere) {
    Material white;
    white.base_color_factor = Eigen::Vector4f(1, 1, 1, 1);
    white.specular_weight = 0.0f;  // pure Lambert
    FurnaceResult r = furnace(white, 64);
    EXPECT_NEAR(r.mean, 1.0, 0.01);
    EXPECT_GT(r.min, 0.8);
    EXPECT_LT(r.max, 1.2);
}

TEST(PathTracer, WhiteFurnaceGgxNeverExceedsOne) {
    // Single-scattering GGX loses energy to shadowing-masking, most at high roughness (Kulla and
    // Conty 2017: up to ~60% at grazing angles for roughness 1), so the lower bounds shrink.
    const std::pair<float, double> cases[] = {{0.1f, 0.95}, {0.5f, 0.85}, {1.0f, 0.55}};
    for (auto [roughness, lower] : cases) {
        Material metal;
        metal.base_color_factor = Eigen::Vector4f(1, 1, 1, 1);
        metal.metallic = 1.0f;
        metal.roughness = roughness;
        FurnaceResult r = furnace(metal, 64);
        EXPECT_LE(r.mean, 1.0 + 0.01) << roughness;
        EXPECT_GT(r.mean, lower) << roughness;
        EXPECT_LE(r.max, 1.0 + 0.1) << roughness;
        // Dielectric on white diffuse, too.
        Material plastic;
        plastic.base_color_factor = Eigen::Vector4f(1, 1, 1, 1);
        plastic.roughness = roughness;
        FurnaceResult p = furnace(plastic, 64);
        EXPECT_LE(p.mean, 1.0 + 0.01) << roughness;
    }
}

RgbImage small_scene(int spp, std::uint64_t seed, int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    EmbreeDevice device;
    Material red;
    red.base_color_factor = Eigen::Vector4f(0.8f, 0.2f, 0.1f, 1);
    red.roughness = 0.4f;
    ShapeBvh sphere(device, 60.0, red);
    Mesh floor = test::square_mesh(2000);
    ShapeBvh floor_shape(device, floor);
    RectLight light;
    light.corner = Vec3(-100, -300, 300);
    light.edge_u = Vec3(0, 0, 200);
    light.edge_v = Vec3(200, 0, 0);  // normal edge_u × edge_v = +y: down onto the sphere
    light.radiance = Rgb(8, 8, 8);
    FrameScene scene(
        device,
        {{&sphere, {Mat3::Identity(), Vec3(0, 0, 450)}, false},
         {&floor_shape, {axis_angle(Vec3::UnitX(), M_PI / 2), Vec3(0, 60, 450)}, true}},
        {light});
    Environment env(Rgb(0.2f, 0.2f, 0.25f));
    LightSet lights(scene, {{Vec3(200, -200, 200), Rgb(2e4, 2e4, 2e4)}}, env);
    const Camera cam = test::small_camera(80, 60);
    RenderSettings settings;
    settings.spp = spp;
    settings.seed = seed;
    return render_rgb(scene, cam, lights, env, Background{}, settings);
}

TEST(PathTracer, SameSeedSameBytesWhateverTheThreadCount) {
    RgbImage one = small_scene(8, 7, 1), two = small_scene(8, 7, 2);
    ASSERT_EQ(one.linear.size(), two.linear.size());
    for (size_t i = 0; i < one.linear.size(); ++i)
        ASSERT_EQ(one.linear[i], two.linear[i]) << i;  // bitwise-equal floats
    EXPECT_EQ(one.srgb8(), two.srgb8());
    RgbImage other = small_scene(8, 8, 2);
    EXPECT_NE(one.srgb8(), other.srgb8());
}

double rmse(const RgbImage& a, const RgbImage& b) {
    double s = 0;
    for (size_t i = 0; i < a.linear.size(); ++i) s += (a.linear[i] - b.linear[i]).squaredNorm();
    return std::sqrt(s / (3.0 * a.linear.size()));
}

TEST(PathTracer, RmseFallsAtLeastAsOneOverSqrtSpp) {
    RgbImage reference = small_scene(1024, 99, 2);
    const double e4 = rmse(small_scene(4, 1, 2), reference);
    const double e16 = rmse(small_scene(16, 1, 2), reference);
    const double e64 = rmse(small_scene(64, 1, 2), reference);
    // 1/√spp predicts a factor 2 per 4× samples; allow for noise in the estimate itself and the
    // reference's own error.
    EXPECT_GT(e4 / e16, 1.7) << e4 << " " << e16;
    EXPECT_GT(e16 / e64, 1.6) << e16 << " " << e64;
}

TEST(PathTracer, NoNanOrInfPixels) {
    RgbImage img = small_scene(4, 3, 2);
    for (const Rgb& c : img.linear) ASSERT_TRUE(c.allFinite());
}

}  // namespace
}  // namespace ov9d
