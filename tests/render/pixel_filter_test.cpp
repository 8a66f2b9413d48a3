// The pixel filter: its samples follow the Blackman–Harris window (χ² against the window's own
// integrals, not against the sampler's table), the box is the former jitter bit for bit, bad
// widths are refused, and a rendered edge spreads into the neighbouring pixels by exactly the
// window's mass beyond the pixel border.
#include "ov9d/render/pixel_filter.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "chi2.h"
#include "ov9d/core/error.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/path_tracer.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

// ∫ of the window over [a, b] (offsets from the pixel's centre).
double window_integral(double a, double b, double width) {
    return test::adaptive_simpson(
        [width](double x) { return PixelFilter::blackman_harris(x, width); }, a, b, 1e-12, 30);
}

class PixelFilterChi2 : public ::testing::TestWithParam<double> {};

TEST_P(PixelFilterChi2, BlackmanHarrisSamplesFollowTheWindow) {
    const double width = GetParam();
    const PixelFilter filter(PixelFilter::Kind::BlackmanHarris, width);
    constexpr int kBins = 24, kSamples = 1000000;
    std::mt19937_64 rng(0x5eed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<double> observed(kBins * kBins, 0.0);
    const double lo = 0.5 - width / 2;  // the support, relative to the top-left corner
    for (int k = 0; k < kSamples; ++k) {
        const Vec2 p = filter.sample({uniform(rng), uniform(rng)});
        const int bx = int((p.x() - lo) / width * kBins), by = int((p.y() - lo) / width * kBins);
        ASSERT_TRUE(bx >= 0 && bx < kBins && by >= 0 && by < kBins)
            << "sample (" << p.x() << ", " << p.y() << ") outside the window";
        observed[size_t(by) * kBins + bx] += 1;
    }
    const double total = window_integral(-width / 2, width / 2, width);
    std::vector<double> share(kBins);
    for (int b = 0; b < kBins; ++b)
        share[size_t(b)] = window_integral(-width / 2 + width * b / kBins,
                                           -width / 2 + width * (b + 1) / kBins, width) /
                           total;
    std::vector<double> expected(kBins * kBins);
    for (int y = 0; y < kBins; ++y)
        for (int x = 0; x < kBins; ++x)
            expected[size_t(y) * kBins + x] = kSamples * share[size_t(x)] * share[size_t(y)];
    const test::Chi2Result r = test::chi2_test(observed, expected, 0.01, 3);
    EXPECT_TRUE(r.pass) << "width " << width << ": " << r.message;
}

INSTANTIATE_TEST_SUITE_P(Widths, PixelFilterChi2, ::testing::Values(1.0, 1.5, 2.5));

TEST(PixelFilter, TheBoxIsTheJitterItselfAndItsDensityIsThePixel) {
    const PixelFilter box;
    for (const Vec2& u : {Vec2(0, 0), Vec2(0.3, 0.7), Vec2(0.999999, 0.5)}) {
        const Vec2 p = box.sample(u);
        EXPECT_EQ(p.x(), u.x());
        EXPECT_EQ(p.y(), u.y());
    }
    EXPECT_EQ(box.pdf({0.2, 0.9}), 1.0);
    EXPECT_EQ(box.pdf({1.2, 0.5}), 0.0);
    const PixelFilter bh(PixelFilter::Kind::BlackmanHarris, 1.5);
    EXPECT_GT(bh.pdf({1.2, 0.5}), 0.0);  // 0.7 px from the centre: inside the window
    EXPECT_EQ(bh.pdf({1.3, 0.5}), 0.0);  // 0.8 px: outside
}

TEST(PixelFilter, BadWidthsAreRefusedNamingThem) {
    const auto message = [](PixelFilter::Kind kind, double width) {
        try {
            PixelFilter f(kind, width);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(PixelFilter::Kind::BlackmanHarris, 0).find("width must be in (0, 3]"),
              std::string::npos);
    EXPECT_NE(message(PixelFilter::Kind::BlackmanHarris, 3.5).find("not 3.5"), std::string::npos);
    EXPECT_NE(message(PixelFilter::Kind::BlackmanHarris, std::nan("")).find("width must be"),
              std::string::npos);
    EXPECT_NE(message(PixelFilter::Kind::Box, 2).find("1 pixel wide"), std::string::npos);
    EXPECT_THROW(parse_pixel_filter_kind("gaussian"), Error);
    EXPECT_EQ(parse_pixel_filter_kind("blackman_harris"), PixelFilter::Kind::BlackmanHarris);
}

// The mean over a column of a rect light's image whose left edge falls exactly on the border
// between columns `edge - 1` and `edge`, seen directly against black.
std::vector<double> edge_columns(const PixelFilter& filter, int edge) {
    EmbreeDevice device;
    const Camera cam = test::small_camera(32, 64);
    const double z = 500, x_edge = (edge - cam.cx()) / cam.fx() * z;
    RectLight light;  // facing the camera (normal −z), reaching far past the frame
    light.corner = Vec3(x_edge, -2000, z);
    light.edge_u = Vec3(0, 4000, 0);
    light.edge_v = Vec3(4000, 0, 0);
    light.radiance = Rgb(1, 1, 1);
    FrameScene scene(device, {}, {light});
    Environment env(Rgb(0, 0, 0));
    LightSet lights(scene, {}, env);
    RenderSettings settings;
    settings.spp = 1024;  // 65,536 samples a column: σ of the spread ≈ 6% of it
    settings.filter = filter;
    Background black;
    black.kind = Background::Kind::Constant;
    const RgbImage img = render_rgb(scene, cam, lights, env, black, settings);
    std::vector<double> columns(size_t(cam.width), 0.0);
    for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x)
            columns[size_t(x)] += img.linear[size_t(y) * cam.width + x][0] / cam.height;
    return columns;
}

TEST(PixelFilter, AnEdgeSpreadsByTheWindowsMassBeyondThePixelBorder) {
    constexpr int kEdge = 16;
    const std::vector<double> box = edge_columns(PixelFilter(), kEdge);
    EXPECT_EQ(box[kEdge - 2], 0.0);
    EXPECT_EQ(box[kEdge - 1], 0.0);
    EXPECT_NEAR(box[kEdge], 1.0, 1e-6);

    const double width = 1.5;
    const std::vector<double> bh =
        edge_columns(PixelFilter(PixelFilter::Kind::BlackmanHarris, width), kEdge);
    // Column edge − 1's samples reach the light beyond 0.5 px right of its centre.
    const double beyond =
        window_integral(0.5, width / 2, width) / window_integral(-width / 2, width / 2, width);
    ASSERT_GT(beyond, 0.001);
    EXPECT_EQ(bh[kEdge - 2], 0.0);  // 1.5 px from the edge: out of reach
    EXPECT_NEAR(bh[kEdge - 1], beyond, 0.25 * beyond);
    EXPECT_NEAR(bh[kEdge], 1.0 - beyond, 0.25 * beyond);
    EXPECT_NEAR(bh[kEdge + 1], 1.0, 1e-6);
}

}  // namespace
}  // namespace ov9d
