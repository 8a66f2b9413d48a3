// The RGB pass: energy conservation (white furnace), determinism, convergence, and non-finite
// samples counted rather than hidden.
#include "ov9d/render/path_tracer.h"

#include <tbb/global_control.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ov9d/core/log.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/gt_passes.h"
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

// Inside a closed grey room that glows uniformly (emission e, Lambert albedo a) every point sends
// e plus a times what arrives, so a path of at most N surface interactions sees
// e (1 + a + … + a^(N−1)). Russian roulette ends most of those paths early and reweights the
// rest; the mean must not move, with or without it.
TEST(PathTracer, RussianRouletteKeepsAGlowingRoomsMultipleBouncesUnbiased) {
    const double e = 0.2, a = 0.75;
    const int max_depth = 10;
    Mesh room = test::uv_sphere_mesh(500, 16, 32);
    room.materials[0].base_color_factor = Eigen::Vector4f(float(a), float(a), float(a), 1);
    room.materials[0].specular_weight = 0.0f;
    room.materials[0].emission = Eigen::Vector3f::Constant(float(e));
    EmbreeDevice device;
    ShapeBvh shape(device, room);
    FrameScene scene(device, {{&shape, {Mat3::Identity(), Vec3::Zero()}, true}});
    const Environment env;
    const LightSet lights(scene, {}, env);
    const Camera cam = test::small_camera(32, 24);
    const double expected = e * (1 - std::pow(a, max_depth)) / (1 - a);
    // Roulette from the first bounce, from the default vertex, and none.
    for (const int rr_start_depth : {1, 3, max_depth}) {
        RenderSettings settings;
        settings.spp = 64;
        settings.max_depth = max_depth;
        settings.rr_start_depth = rr_start_depth;
        const RgbImage img = render_rgb(scene, cam, lights, env, Background{}, settings);
        double mean = 0;
        for (const Rgb& c : img.linear) mean += c.mean();
        mean /= double(img.linear.size());
        EXPECT_NEAR(mean, expected, 0.015 * expected) << "roulette from vertex " << rr_start_depth;
    }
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

TEST(PathTracer, NoSampleOfAHealthySceneIsDropped) {
    RgbImage img = small_scene(4, 3, 2);
    EXPECT_EQ(img.dropped_samples, 0);
    EXPECT_EQ(img.first_dropped_x, -1);
    EXPECT_EQ(img.first_dropped_y, -1);
    for (const Rgb& c : img.linear) ASSERT_TRUE(c.allFinite());
}

// Collects the log lines of its lifetime.
struct LogLines {
    std::vector<std::string> lines;
    LogSink previous;
    LogLines() {
        previous = set_log_sink([this](const std::string& line) { lines.push_back(line); });
    }
    ~LogLines() { set_log_sink(previous); }
};

constexpr float kEnvironment = 0.5f;

// An analytic sphere with infinite emission (legal in Material) in a constant environment:
// every sample whose camera ray meets it carries infinite radiance; every other sample sees the
// environment alone, exactly kEnvironment. Spheres are no next-event lights, so nothing else
// is touched.
RgbImage infinite_emitter(const Vec3& centre, double radius, int spp, int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    EmbreeDevice device;
    Material hot;
    hot.emission = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
    ShapeBvh sphere(device, radius, hot);
    FrameScene scene(device, {{&sphere, {Mat3::Identity(), centre}, false}});
    Environment env(Rgb::Constant(kEnvironment));
    LightSet lights(scene, {}, env);
    RenderSettings settings;
    settings.spp = spp;
    return render_rgb(scene, test::small_camera(64, 48), lights, env, Background{}, settings);
}

TEST(PathTracer, NonFiniteSamplesAreDroppedCountedAndWarnedOnce) {
    const int spp = 8;
    const Vec3 centre(10, -5, 400);
    const double radius = 60;
    LogLines log;
    const RgbImage img = infinite_emitter(centre, radius, spp, 2);
    const Camera cam = test::small_camera(64, 48);
    auto meets_sphere = [&](double px, double py) {
        return test::ray_sphere(Vec3::Zero(), camera_ray_dir(cam, px, py), centre, radius) > 0;
    };
    // A pixel's samples are each black (dropped) or kEnvironment, so the image tells how many
    // each pixel dropped; they must add up to the count, and the first is the reported one.
    std::int64_t from_pixels = 0, inside = 0, first = -1;
    for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x) {
            const Rgb& c = img.linear[size_t(y) * cam.width + x];
            ASSERT_TRUE(c.allFinite()) << x << "," << y;
            const double kept = c.x() / kEnvironment * spp;
            ASSERT_EQ(kept, std::round(kept)) << x << "," << y;
            const int dropped = spp - int(kept);
            from_pixels += dropped;
            if (dropped > 0 && first < 0) first = std::int64_t(y) * cam.width + x;
            // The silhouette is convex: a pixel whose corners all meet the sphere is all inside.
            if (meets_sphere(x, y) && meets_sphere(x + 1, y) && meets_sphere(x, y + 1) &&
                meets_sphere(x + 1, y + 1)) {
                EXPECT_EQ(dropped, spp) << x << "," << y;
                ++inside;
            }
        }
    EXPECT_GT(inside, 100);
    EXPECT_EQ(img.dropped_samples, from_pixels);
    EXPECT_GE(img.dropped_samples, inside * spp);
    EXPECT_EQ(std::int64_t(img.first_dropped_y) * cam.width + img.first_dropped_x, first);
    // One warning for the frame, naming the count and the first pixel.
    ASSERT_EQ(log.lines.size(), 1u);
    EXPECT_NE(log.lines[0].find(std::to_string(img.dropped_samples) + " of " +
                                std::to_string(cam.width * cam.height * spp)),
              std::string::npos)
        << log.lines[0];
    EXPECT_NE(log.lines[0].find("pixel (" + std::to_string(img.first_dropped_x) + ", " +
                                std::to_string(img.first_dropped_y) + ")"),
              std::string::npos)
        << log.lines[0];

    // The count and the first pixel do not depend on the thread count.
    const RgbImage one_thread = infinite_emitter(centre, radius, spp, 1);
    EXPECT_EQ(one_thread.dropped_samples, img.dropped_samples);
    EXPECT_EQ(one_thread.first_dropped_x, img.first_dropped_x);
    EXPECT_EQ(one_thread.first_dropped_y, img.first_dropped_y);
}

TEST(PathTracer, InsideAnInfiniteEmitterEverySampleIsDropped) {
    LogLines log;
    const RgbImage img = infinite_emitter(Vec3::Zero(), 1000, 4, 2);
    EXPECT_EQ(img.dropped_samples, 64 * 48 * 4);
    EXPECT_EQ(img.first_dropped_x, 0);
    EXPECT_EQ(img.first_dropped_y, 0);
    for (const Rgb& c : img.linear) ASSERT_EQ(c, Rgb::Zero());
    ASSERT_EQ(log.lines.size(), 1u);
    EXPECT_NE(log.lines[0].find("pixel (0, 0), sample 0"), std::string::npos) << log.lines[0];
}

TEST(PathTracer, ANonFiniteExactBackgroundDropsEverySampleOfItsPixels) {
    LogLines log;
    EmbreeDevice device;
    ShapeBvh sphere(device, 10.0, Material{});
    // Out of the frame: every pixel is the background, known without sampling.
    FrameScene scene(device, {{&sphere, {Mat3::Identity(), Vec3(5000, 0, 100)}, false}});
    const Environment env(Rgb(0.5f, 0.5f, 0.5f));
    const LightSet lights(scene, {}, env);
    Background bg;
    bg.kind = Background::Kind::Constant;
    bg.color = Rgb(1, std::numeric_limits<float>::infinity(), 1);
    RenderSettings settings;
    settings.spp = 4;
    const RgbImage img = render_rgb(scene, test::small_camera(64, 48), lights, env, bg, settings);
    EXPECT_EQ(img.dropped_samples, 64 * 48 * 4);
    for (const Rgb& c : img.linear) ASSERT_EQ(c, Rgb::Zero());
    EXPECT_EQ(log.lines.size(), 1u);
}

}  // namespace
}  // namespace ov9d
