// Adaptive sampling: where its passes end, what its two error measures are on samples whose
// moments are known, and, on a rendered scene, that pixels stop only at the pass ends, that the
// noisy ones take more samples than the flat ones, that neighbours keep a silhouette's pixels
// going, that an unreachable threshold is the fixed-spp render, that the frame measure buys a
// lower 8-bit error for its samples than the pixel measure, and that the thread count changes
// nothing.
#include "ov9d/render/adaptive_sampling.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "ov9d/core/error.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/path_tracer.h"
#include "ov9d/render/shape_bvh.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

std::vector<int> pass_ends(const AdaptiveSampling& a, int max_spp) {
    std::vector<int> ends;
    for (int taken = 0; taken < max_spp; taken = a.pass_end(taken, max_spp))
        ends.push_back(a.pass_end(taken, max_spp));
    return ends;
}

TEST(AdaptiveSampling, PassesEndAtPowerOfTwoMultiplesOfTheMinimumAndAtTheLastSample) {
    AdaptiveSampling a;
    EXPECT_EQ(pass_ends(a, 200), (std::vector<int>{200}));  // off: one pass
    a.noise_threshold = 0.01;
    a.min_spp = 16;
    EXPECT_EQ(pass_ends(a, 200), (std::vector<int>{16, 32, 64, 128, 200}));
    a.min_spp = 12;
    EXPECT_EQ(pass_ends(a, 96), (std::vector<int>{12, 24, 48, 96}));
    a.min_spp = 64;
    EXPECT_EQ(pass_ends(a, 32), (std::vector<int>{32}));
}

TEST(AdaptiveSampling, ErrorIsTheStandardErrorOverTheSquareRootOfTheMean) {
    // Samples 0.1 and 0.3 alternating in red, constant 0.2 in green and blue: mean (0.2, 0.2,
    // 0.2); red's sample variance over n samples is 0.01·n/(n − 1), its standard error that over
    // n under the root; green's and blue's are 0.
    PixelMoments m;
    EXPECT_TRUE(std::isinf(m.relative_error()));
    const int n = 64;
    for (int i = 0; i < n; ++i) m.add(Rgb(i % 2 ? 0.3f : 0.1f, 0.2f, 0.2f));
    ASSERT_EQ(m.count(), n);
    const double standard_error = std::sqrt(0.01 * n / (n - 1) / n);
    EXPECT_NEAR(m.relative_error(), standard_error / (1e-4 + std::sqrt(0.6)), 1e-6);

    // Constant samples have no error at all, however bright.
    PixelMoments flat;
    for (int i = 0; i < 16; ++i) flat.add(Rgb(5, 5, 5));
    EXPECT_NEAR(flat.relative_error(), 0.0, 1e-9);
}

TEST(AdaptiveSampling, FrameErrorIsTheSamplesDeviationIn8BitLevelsOverTheirCount) {
    // Red alternating 0.1 and 0.3 (mean 0.2, variance 0.01·n/(n − 1)), green and blue constant:
    // only red counts, through the sRGB curve's slope at 0.2.
    const int n = 64;
    PixelMoments m;
    EXPECT_TRUE(std::isinf(m.levels_per_sample()));
    for (int i = 0; i < n; ++i) m.add(Rgb(i % 2 ? 0.3f : 0.1f, 0.2f, 0.2f));
    const double slope_02 = 1.055 / 2.4 * std::pow(0.2, 1.0 / 2.4 - 1.0);
    EXPECT_NEAR(m.levels_per_sample(), 255 * slope_02 * std::sqrt(0.01 * n / (n - 1)) / n, 1e-6);
    EXPECT_EQ(m.error(AdaptiveError::Frame), m.levels_per_sample());
    EXPECT_EQ(m.error(AdaptiveError::Pixel), m.relative_error());

    // Dark: the curve's linear toe (slope 12.92), so the same absolute noise weighs far more.
    PixelMoments dark;
    for (int i = 0; i < n; ++i) dark.add(Rgb(0.0f, i % 2 ? 0.002f : 0.0f, 0.0f));
    EXPECT_NEAR(dark.levels_per_sample(), 255 * 12.92 * std::sqrt(1e-6 * n / (n - 1)) / n, 1e-6);

    // The written value clips at white. A mean of 1.5 whose standard error is 0.126 is surely
    // above it: it counts (almost) nothing, where at white's slope it would count 1.77 levels.
    PixelMoments bright;
    for (int i = 0; i < n; ++i) bright.add(Rgb(0, 0, i % 2 ? 2.5f : 0.5f));
    const double white_slope = 1.055 / 2.4;
    EXPECT_LT(bright.levels_per_sample(),
              1e-3 * 255 * white_slope * std::sqrt(1.0 * n / (n - 1)) / n);
    // A mean of 1.05 that one bright sample in seven (6.35 among 0.165s) lifted past white, with
    // a standard error of 0.27, may well lie below it: weighed by that chance, Φ(−0.18) = 0.43.
    PixelMoments near_white;
    double sum = 0, sum_sq = 0;
    const int k = 63;
    for (int i = 0; i < k; ++i) {
        const float v = i % 7 == 0 ? 6.35f : 0.165f;
        near_white.add(Rgb(0, 0, v));
        sum += v, sum_sq += double(v) * v;
    }
    const double mean = sum / k, var = (sum_sq - sum * mean) / (k - 1);
    const double se = std::sqrt(var / k);
    ASSERT_NEAR(mean, 1.048, 1e-3);
    const double chance_below = 0.5 * std::erfc((mean - 1) / (std::sqrt(2.0) * se));
    EXPECT_NEAR(chance_below, 0.43, 0.005);
    EXPECT_NEAR(near_white.levels_per_sample(),
                255 * white_slope * chance_below * std::sqrt(var) / k, 1e-6);
}

// The path tracer test's scene: a glossy red sphere on a floor, a rect light and a point light
// (hard and soft shadows), and a dim environment.
struct SphereScene {
    EmbreeDevice device;
    Material red;
    Mesh floor = test::square_mesh(2000);  // the floor's shape points to it
    std::optional<ShapeBvh> sphere, floor_shape;
    std::optional<FrameScene> scene;
    std::optional<Environment> env;
    std::optional<LightSet> lights;
    Camera cam = test::small_camera(80, 60);

    SphereScene() {
        red.base_color_factor = Eigen::Vector4f(0.8f, 0.2f, 0.1f, 1);
        red.roughness = 0.4f;
        sphere.emplace(device, 60.0, red);
        floor_shape.emplace(device, floor);
        RectLight light;
        light.corner = Vec3(-100, -300, 300);
        light.edge_u = Vec3(0, 0, 200);
        light.edge_v = Vec3(200, 0, 0);
        light.radiance = Rgb(8, 8, 8);
        scene.emplace(
            device,
            std::vector<RenderInstance>{
                {&*sphere, {Mat3::Identity(), Vec3(0, 0, 450)}, false},
                {&*floor_shape, {axis_angle(Vec3::UnitX(), M_PI / 2), Vec3(0, 60, 450)}, true}},
            std::vector<RectLight>{light});
        env.emplace(Rgb(0.2f, 0.2f, 0.25f));
        lights.emplace(*scene, std::vector<PointLight>{{Vec3(200, -200, 200), Rgb(2e4, 2e4, 2e4)}},
                       *env);
    }

    RgbImage render(int spp, double threshold, int min_spp, int threads, std::uint64_t seed = 7,
                    AdaptiveError error = AdaptiveError::Pixel) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        RenderSettings s;
        s.spp = spp;
        s.seed = seed;
        s.adaptive.noise_threshold = threshold;
        s.adaptive.min_spp = min_spp;
        s.adaptive.error = error;
        return render_rgb(*scene, cam, *lights, *env, Background{}, s);
    }
};

// A threshold no noisy pixel reaches gives the fixed render: bit for bit where a pixel has any
// noise; where all its samples are equal (the world seen past the object) the error is exactly 0,
// the pixel stops at the first check, and its mean of fewer equal samples differs by rounding.
TEST(AdaptiveSampling, AnUnreachableThresholdIsTheFixedRender) {
    SphereScene s;
    const RgbImage fixed = s.render(32, 0, 16, 2);
    const RgbImage adaptive = s.render(32, 1e-12, 8, 2);
    ASSERT_EQ(fixed.linear.size(), adaptive.linear.size());
    int full = 0, early = 0;
    for (size_t i = 0; i < fixed.linear.size(); ++i) {
        const int n = adaptive.samples_per_pixel[i];
        if (n == 32) {
            ++full;
            ASSERT_EQ(fixed.linear[i], adaptive.linear[i]) << i;
        } else {
            ASSERT_EQ(n, fixed.samples_per_pixel[i] == 0 ? 0 : 8) << i;
            early += n == 8;
            ASSERT_LT((fixed.linear[i] - adaptive.linear[i]).cwiseAbs().maxCoeff(), 1e-6f) << i;
            // What they see is the world and nothing else (the sky above the floor's horizon).
            ASSERT_LT((adaptive.linear[i] - Rgb(0.2f, 0.2f, 0.25f)).cwiseAbs().maxCoeff(), 1e-6f)
                << i;
        }
    }
    // The sphere and the lit floor are noisy and go the whole way.
    EXPECT_GT(full, 1000) << full << " full, " << early << " stopped at the first check";
}

TEST(AdaptiveSampling, SameBytesAndSampleCountsWhateverTheThreadCount) {
    SphereScene s;
    for (const AdaptiveError error : {AdaptiveError::Pixel, AdaptiveError::Frame}) {
        const double threshold = error == AdaptiveError::Pixel ? 0.02 : 0.4;
        const RgbImage one = s.render(256, threshold, 8, 1, 7, error);
        const RgbImage two = s.render(256, threshold, 8, 2, 7, error);
        EXPECT_EQ(one.samples_per_pixel, two.samples_per_pixel);
        for (size_t i = 0; i < one.linear.size(); ++i) ASSERT_EQ(one.linear[i], two.linear[i]) << i;
        // Not all at one count: the threshold stopped some pixels and not others.
        const std::set<int> counts(one.samples_per_pixel.begin(), one.samples_per_pixel.end());
        EXPECT_GE(counts.size(), 4u);
    }
}

// Per pixel, the error a fixed-spp render leaves: |pixel − reference| summed over channels,
// over the square root of the reference's channel sum (the measure adaptive sampling bounds).
std::vector<double> relative_errors(const RgbImage& img, const RgbImage& reference) {
    std::vector<double> e(img.linear.size());
    for (size_t i = 0; i < e.size(); ++i)
        e[i] = (img.linear[i] - reference.linear[i]).cwiseAbs().sum() /
               (1e-4 + std::sqrt(std::max(0.0f, reference.linear[i].sum())));
    return e;
}

TEST(AdaptiveSampling, NoisyPixelsTakeMoreSamplesAndFlatOnesStopEarly) {
    SphereScene s;
    const int max_spp = 512, min_spp = 8;
    const RgbImage adaptive = s.render(max_spp, 0.02, min_spp, 2);
    // Only the check points (0: pixels that see just the constant world), both ends used.
    const std::set<int> allowed{0, 8, 16, 32, 64, 128, 256, 512};
    std::set<int> seen(adaptive.samples_per_pixel.begin(), adaptive.samples_per_pixel.end());
    for (int n : seen) EXPECT_TRUE(allowed.count(n)) << n << " samples";
    EXPECT_TRUE(seen.count(min_spp));
    EXPECT_TRUE(seen.count(max_spp));
    const double mean_spp =
        std::accumulate(adaptive.samples_per_pixel.begin(), adaptive.samples_per_pixel.end(), 0.0) /
        double(adaptive.samples_per_pixel.size());
    EXPECT_LT(mean_spp, 0.5 * max_spp);

    // Which pixels are noisy, measured independently: a 16-spp render of another seed against
    // a 2048-spp reference. The noisiest tenth must have taken more samples on average than the
    // flattest tenth, by a wide margin.
    const RgbImage reference = s.render(2048, 0, 16, 2, 99);
    const std::vector<double> err = relative_errors(s.render(16, 0, 16, 2, 3), reference);
    std::vector<size_t> order(err.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return err[a] < err[b]; });
    const size_t tenth = order.size() / 10;
    double flat = 0, noisy = 0;
    for (size_t k = 0; k < tenth; ++k) {
        flat += adaptive.samples_per_pixel[order[k]];
        noisy += adaptive.samples_per_pixel[order[order.size() - 1 - k]];
    }
    EXPECT_GT(noisy, 4 * flat) << "noisiest tenth " << noisy / tenth << " spp, flattest "
                               << flat / tenth;

    // What it buys: at about the same samples in all, a lower worst-decile relative error than
    // the fixed render.
    const int equal_spp = std::max(1, int(std::lround(mean_spp)));
    std::vector<double> e_fixed = relative_errors(s.render(equal_spp, 0, 16, 2), reference);
    std::vector<double> e_adaptive = relative_errors(adaptive, reference);
    const auto decile90 = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() * 9 / 10, v.end());
        return v[v.size() * 9 / 10];
    };
    EXPECT_LT(decile90(e_adaptive), decile90(e_fixed))
        << "at " << equal_spp << " spp each (adaptive: mean " << mean_spp << ")";
}

// A small white ball under a rectangle light, seen against a nearly black sky: a sample that
// misses the ball's edge is dark and one that hits it is bright, so the silhouette's pixels are
// far noisier than the lit surface's.
struct BallOnBlack {
    EmbreeDevice device;
    Material white;
    std::optional<ShapeBvh> ball;
    std::optional<FrameScene> scene;
    Environment env{Rgb(0.02f, 0.02f, 0.02f)};  // a dark grey sky
    std::optional<LightSet> lights;
    Camera cam = test::small_camera(80, 60);

    BallOnBlack() {
        white.base_color_factor = Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1);
        ball.emplace(device, 30.0, white);
        RectLight light;
        light.corner = Vec3(-150, -400, 300);
        light.edge_u = Vec3(0, 0, 300);
        light.edge_v = Vec3(300, 0, 0);
        light.radiance = Rgb(3, 3, 3);
        scene.emplace(device,
                      std::vector<RenderInstance>{{&*ball, {Mat3::Identity(), Vec3(0, 0, 600)}}},
                      std::vector<RectLight>{light});
        lights.emplace(*scene, std::vector<PointLight>{}, env);
    }

    RgbImage render(int spp, double threshold, AdaptiveError error, std::uint64_t seed = 7) {
        RenderSettings s;
        s.spp = spp;
        s.seed = seed;
        s.adaptive.noise_threshold = threshold;
        s.adaptive.min_spp = 8;
        s.adaptive.error = error;
        return render_rgb(*scene, cam, *lights, env, Background{}, s);
    }
};

// Squared error of the 8-bit sRGB image (unrounded) against the reference's, summed over pixels.
double srgb_squared_error(const RgbImage& img, const RgbImage& reference) {
    double sum = 0;
    for (size_t i = 0; i < img.linear.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const auto level = [](float v) {
                return 255.0 * linear_to_srgb(std::clamp(v, 0.0f, 1.0f));
            };
            const double d = level(img.linear[i][c]) - level(reference.linear[i][c]);
            sum += d * d;
        }
    return sum;
}

double mean_spp(const RgbImage& img) {
    return std::accumulate(img.samples_per_pixel.begin(), img.samples_per_pixel.end(), 0.0) /
           double(img.samples_per_pixel.size());
}

// What the frame measure is for: for the samples spent, a lower 8-bit error than Cycles' measure,
// which holds the silhouette's pixels to the lit surface's error at a cost ∝ their variance.
// (Measured: 7.2 spp for 90.5 levels², against 6.7 spp for 143 levels².)
TEST(AdaptiveSampling, FrameErrorSpendsItsSamplesWhereThe8BitErrorFallsMost) {
    BallOnBlack w;
    const RgbImage reference = w.render(8192, 0, AdaptiveError::Pixel, 99);
    const RgbImage frame = w.render(1024, 0.4, AdaptiveError::Frame);
    const RgbImage pixel = w.render(1024, 0.04, AdaptiveError::Pixel);
    const double n_frame = mean_spp(frame), n_pixel = mean_spp(pixel);
    // About the same samples, so that error × samples (constant at fixed allocation while the
    // reference's own noise is small) compares the two allocations.
    ASSERT_LT(std::max(n_frame, n_pixel) / std::min(n_frame, n_pixel), 1.25)
        << n_frame << " and " << n_pixel << " spp";
    const double cost_frame = srgb_squared_error(frame, reference) * n_frame;
    const double cost_pixel = srgb_squared_error(pixel, reference) * n_pixel;
    EXPECT_LT(cost_frame, 0.8 * cost_pixel)
        << "frame: " << n_frame << " spp, " << srgb_squared_error(frame, reference)
        << " levels²; pixel: " << n_pixel << " spp, " << srgb_squared_error(pixel, reference);
}

// A pixel that sees only the world at its centre but has a surface beside it (a silhouette or
// the floor's far edge) may draw its first samples all on the world: zero variance, converged
// alone. Its noisy neighbours must keep it going; the world's pixels further away stop at once.
TEST(AdaptiveSampling, NeighboursKeepASilhouettesPixelsGoing) {
    SphereScene s;
    const int min_spp = 4;
    const RgbImage adaptive = s.render(256, 0.02, min_spp, 2);
    const std::vector<float> depth = render_gt(*s.scene, s.cam).depth_mm;
    const int W = s.cam.width, H = s.cam.height;
    int edge = 0, edge_kept = 0, open_world_at_min = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t p = size_t(y) * W + x;
            if (depth[p] > 0 || adaptive.samples_per_pixel[p] == 0) continue;
            bool beside_surface = false;
            for (int ny = std::max(0, y - 1); ny <= std::min(H - 1, y + 1); ++ny)
                for (int nx = std::max(0, x - 1); nx <= std::min(W - 1, x + 1); ++nx)
                    beside_surface |= depth[size_t(ny) * W + nx] > 0;
            if (beside_surface) {
                ++edge;
                edge_kept += adaptive.samples_per_pixel[p] > min_spp;
            } else {
                open_world_at_min += adaptive.samples_per_pixel[p] == min_spp;
            }
        }
    ASSERT_GT(edge, 20);
    EXPECT_EQ(edge_kept, edge) << "world pixels beside a surface that stopped at " << min_spp;
    EXPECT_GT(open_world_at_min, 100);
}

TEST(AdaptiveSampling, BadSettingsAreRefused) {
    SphereScene s;
    try {
        s.render(16, 0.01, 0, 1);
        FAIL() << "min_spp 0 accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("minimum samples per pixel must be at least 1"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(s.render(16, -0.5, 8, 1), Error);
}

}  // namespace
}  // namespace ov9d
