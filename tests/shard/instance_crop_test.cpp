#include "ov9d/shard/instance_crop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ov9d/core/camera.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

template <typename T>
Image<T> blank_image(int width, int height, int channels) {
    Image<T> image;
    image.width = width;
    image.height = height;
    image.channels = channels;
    image.pixels.assign(size_t(width) * height * channels, T(0));
    return image;
}

template <typename T>
Image<T> random_image(int width, int height, int channels, unsigned seed) {
    Image<T> image = blank_image<T>(width, height, channels);
    std::mt19937 rng(seed);
    for (T& value : image.pixels) value = static_cast<T>(rng());
    return image;
}

SceneGtInfo gt_info(std::array<int, 4> bbox_visib, double visib_fract) {
    SceneGtInfo info;
    info.bbox_visib = bbox_visib;
    info.visib_fract = visib_fract;
    return info;
}

// ---- the box ----

TEST(InstanceCropBox, CentredOnTheVisiblePixelsWithOneAndAHalfTheirLongerSide) {
    // Visible pixels 100…159 × 50…89: [100, 160) × [50, 90), centre (130, 70).
    const CropBox box = instance_crop_box({100, 50, 59, 39}, {});
    EXPECT_DOUBLE_EQ(box.side, 1.5 * 59);
    EXPECT_DOUBLE_EQ(box.x0, 130 - 44.25);
    EXPECT_DOUBLE_EQ(box.y0, 70 - 44.25);
}

TEST(InstanceCropBox, SideCappedAtMaxSide) {
    const CropBox box = instance_crop_box({10, 20, 400, 300}, {});
    EXPECT_DOUBLE_EQ(box.side, 480);
    EXPECT_DOUBLE_EQ(box.x0, 210.5 - 240);
    EXPECT_DOUBLE_EQ(box.y0, 170.5 - 240);

    InstanceCropSettings settings;
    settings.max_side = 200;
    settings.side_scale = 2;
    EXPECT_DOUBLE_EQ(instance_crop_box({10, 20, 90, 30}, settings).side, 180);
    EXPECT_DOUBLE_EQ(instance_crop_box({10, 20, 101, 30}, settings).side, 200);
}

TEST(InstanceCropBox, AtTheImageEdgeReachesPastItAndCropsToZeroThere) {
    // Visible pixels [0, 80) × [0, 60): centre (40, 30), side 118.5, corner (−19.25, −29.25).
    const CropBox box = instance_crop_box({0, 0, 79, 59}, {});
    EXPECT_DOUBLE_EQ(box.x0, -19.25);
    EXPECT_DOUBLE_EQ(box.y0, -29.25);
    EXPECT_DOUBLE_EQ(box.side, 118.5);

    Image<std::uint8_t> grey = blank_image<std::uint8_t>(640, 480, 3);
    std::fill(grey.pixels.begin(), grey.pixels.end(), 200);
    const Image<std::uint8_t> crop = crop_bilinear(grey, box, 480);
    // Output column i samples x = −19.25 + (i + 0.5) · 118.5 / 480: column 77 at −0.117,
    // column 78 at +0.130. Rows from −29.25: row 117 at −0.242, row 118 at +0.005.
    EXPECT_EQ(crop.at(77, 300, 0), 0);
    EXPECT_EQ(crop.at(78, 300, 0), 200);
    EXPECT_EQ(crop.at(300, 117, 1), 0);
    EXPECT_EQ(crop.at(300, 118, 1), 200);
    EXPECT_EQ(crop.at(0, 0, 2), 0);
    EXPECT_EQ(crop.at(479, 479, 2), 200);
}

TEST(InstanceCropBox, NotVisibleHasNoBox) {
    EXPECT_THROW(instance_crop_box({-1, -1, -1, -1}, {}), Error);
    EXPECT_THROW(instance_crop_box({5, 5, 0, 0}, {}), Error);
}

// ---- which instances ----

TEST(InstanceCropSkip, VisibFractAtTheThresholdIsSkippedAboveItKept) {
    const InstanceCropSettings settings;
    EXPECT_EQ(instance_crop_skip_reason(gt_info({0, 0, 100, 100}, 0.2), settings),
              "visib_fract 0.2 <= 0.2");
    EXPECT_EQ(instance_crop_skip_reason(gt_info({0, 0, 100, 100}, 0.15), settings),
              "visib_fract 0.15 <= 0.2");
    EXPECT_EQ(instance_crop_skip_reason(gt_info({0, 0, 100, 100}, 0.21), settings), "");
    EXPECT_EQ(instance_crop_skip_reason(gt_info({0, 0, 100, 100}, NAN), settings),
              "visib_fract nan <= 0.2");
}

TEST(InstanceCropSkip, BoxUnderMinimumIsSkippedByItsLongerSide) {
    const InstanceCropSettings settings;
    EXPECT_EQ(instance_crop_skip_reason(gt_info({3, 4, 49, 20}, 0.9), settings),
              "box 49 px < 50 px");
    EXPECT_EQ(instance_crop_skip_reason(gt_info({3, 4, 20, 49}, 0.9), settings),
              "box 49 px < 50 px");
    EXPECT_EQ(instance_crop_skip_reason(gt_info({3, 4, 50, 20}, 0.9), settings), "");
    EXPECT_EQ(instance_crop_skip_reason(gt_info({3, 4, 10, 50}, 0.9), settings), "");
}

TEST(InstanceCropSkip, NotVisibleAndOptions) {
    InstanceCropSettings settings;
    EXPECT_EQ(instance_crop_skip_reason(gt_info({-1, -1, -1, -1}, 0.0), settings), "not visible");
    settings.min_visib_fract = 0.5;
    settings.min_box_px = 10;
    EXPECT_EQ(instance_crop_skip_reason(gt_info({0, 0, 20, 20}, 0.45), settings),
              "visib_fract 0.45 <= 0.5");
    EXPECT_EQ(instance_crop_skip_reason(gt_info({0, 0, 20, 20}, 0.55), settings), "");
    EXPECT_EQ(instance_crop_skip_reason(gt_info({0, 0, 9, 9}, 0.55), settings), "box 9 px < 10 px");
    // With every filter off, a one-pixel box (w = h = 0) still has no crop.
    settings.min_visib_fract = 0;
    settings.min_box_px = 0;
    EXPECT_EQ(instance_crop_skip_reason(gt_info({7, 7, 0, 0}, 1.0), settings), "box 0 px < 1 px");
    EXPECT_EQ(instance_crop_skip_reason(gt_info({7, 7, 1, 0}, 1.0), settings), "");
}

TEST(InstanceCropSettings, RejectsNonsense) {
    EXPECT_NO_THROW(check_instance_crop_settings({}));
    InstanceCropSettings settings;
    settings.out_size = 0;
    EXPECT_THROW(check_instance_crop_settings(settings), Error);
    settings = {};
    settings.side_scale = -1;
    EXPECT_THROW(check_instance_crop_settings(settings), Error);
    settings = {};
    settings.max_side = INFINITY;
    EXPECT_THROW(check_instance_crop_settings(settings), Error);
    settings = {};
    settings.min_box_px = -3;
    EXPECT_THROW(check_instance_crop_settings(settings), Error);
}

// ---- intrinsics ----

TEST(InstanceCropIntrinsics, ProjectsToTheCropCoordinates) {
    const Camera source = ycbv_camera();
    const CropBox box = instance_crop_box({100, 50, 59, 39}, {});
    Camera crop = source;
    crop.K = cropped_intrinsics(source.K, box, 480);
    const double k = 480 / box.side;
    EXPECT_DOUBLE_EQ(crop.fx(), source.fx() * k);
    EXPECT_DOUBLE_EQ(crop.cy(), (source.cy() - box.y0) * k);
    EXPECT_TRUE(crop.K.row(2) == Eigen::RowVector3d(0, 0, 1));

    std::mt19937 rng(14);
    std::uniform_real_distribution<double> lateral(-300, 300), depth(300, 2000);
    for (int n = 0; n < 100; ++n) {
        const Vec3 p_cam(lateral(rng), lateral(rng), depth(rng));
        const Vec2 uv = source.project(p_cam);
        const Vec2 uv_crop = crop.project(p_cam);
        EXPECT_NEAR(uv_crop.x(), (uv.x() - box.x0) * k, 1e-9);
        EXPECT_NEAR(uv_crop.y(), (uv.y() - box.y0) * k, 1e-9);
    }
}

TEST(InstanceCropIntrinsics, ADotLandsWhereTheCroppedCameraProjectsIt) {
    const Camera source = ycbv_camera();
    const int u = 131, v = 77;
    Image<std::uint8_t> dot = blank_image<std::uint8_t>(source.width, source.height, 1);
    dot.at(u, v) = 255;
    // k = 480 / 88.5 ≈ 5.42: the dot becomes a block of 5 or 6 pixels a side.
    const CropBox box = instance_crop_box({100, 50, 59, 39}, {});
    const Image<std::uint8_t> crop = crop_nearest(dot, box, 480);
    const Mat3 K_crop = cropped_intrinsics(source.K, box, 480);

    // The surface point seen through the dot's centre, projected by the cropped camera.
    const Vec3 p_cam = back_project_pixel_centre(source.K, u, v, 900.0);
    const Vec3 uvw = K_crop * p_cam;
    const int i = int(std::floor(uvw.x() / uvw.z())), j = int(std::floor(uvw.y() / uvw.z()));
    EXPECT_EQ(crop.at(i, j), 255);

    // All lit pixels lie within the dot's image [(u − x0)·k, (u + 1 − x0)·k) on each axis.
    const double k = 480 / box.side;
    int lit = 0;
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 480; ++x) {
            if (crop.at(x, y) == 0) continue;
            ++lit;
            EXPECT_GE(x + 0.5, (u - box.x0) * k);
            EXPECT_LT(x + 0.5, (u + 1 - box.x0) * k);
            EXPECT_GE(y + 0.5, (v - box.y0) * k);
            EXPECT_LT(y + 0.5, (v + 1 - box.y0) * k);
        }
    EXPECT_GE(lit, 25);
    EXPECT_LE(lit, 36);
}

// ---- bilinear ----

TEST(InstanceCropBilinear, ReproducesALinearRampInsideTheImage) {
    // Pixel (x, y) holds x, y and 250 − x in its three channels: sampled at the continuous
    // point p the ramp is p.x − 0.5, p.y − 0.5 and 250.5 − p.x.
    Image<std::uint8_t> ramp = blank_image<std::uint8_t>(200, 150, 3);
    for (int y = 0; y < 150; ++y)
        for (int x = 0; x < 200; ++x) {
            ramp.at(x, y, 0) = x;
            ramp.at(x, y, 1) = y;
            ramp.at(x, y, 2) = 250 - x;
        }
    const CropBox box{20.3, 10.7, 100};
    const int out_size = 77;  // k = 0.77: no pixel grid lines up
    const Image<std::uint8_t> crop = crop_bilinear(ramp, box, out_size);
    ASSERT_EQ(crop.width, out_size);
    ASSERT_EQ(crop.channels, 3);
    double worst = 0;
    for (int j = 0; j < out_size; ++j)
        for (int i = 0; i < out_size; ++i) {
            const double px = box.x0 + (i + 0.5) * box.side / out_size;
            const double py = box.y0 + (j + 0.5) * box.side / out_size;
            worst = std::max(worst, std::abs(crop.at(i, j, 0) - (px - 0.5)));
            worst = std::max(worst, std::abs(crop.at(i, j, 1) - (py - 0.5)));
            worst = std::max(worst, std::abs(crop.at(i, j, 2) - (250.5 - px)));
        }
    // Rounded to nearest: never more than half a level off (truncation would be up to 1).
    EXPECT_LE(worst, 0.5 + 1e-3);
    // A sample exactly between two centres rounds half up: (12 + 13) / 2 → 13.
    const Image<std::uint8_t> half = crop_bilinear(ramp, {12.5, 5.0, 1.0}, 1);
    EXPECT_EQ(half.at(0, 0, 0), 13);
    EXPECT_EQ(half.at(0, 0, 1), 5);
}

TEST(InstanceCropBilinear, ConstantStaysConstantUpToTheBorders) {
    // RGBA, the crop exactly the image: the outer samples lie within half a pixel of the
    // border, where edge clamping keeps them at the image's value.
    Image<std::uint8_t> flat = blank_image<std::uint8_t>(90, 90, 4);
    const std::uint8_t colour[4] = {17, 128, 255, 1};
    for (size_t n = 0; n < flat.pixels.size(); ++n) flat.pixels[n] = colour[n % 4];
    for (int out_size : {37, 90, 480}) {
        const Image<std::uint8_t> crop = crop_bilinear(flat, {0, 0, 90}, out_size);
        ASSERT_EQ(crop.channels, 4);
        for (size_t n = 0; n < crop.pixels.size(); ++n)
            ASSERT_EQ(crop.pixels[n], colour[n % 4]) << "out_size " << out_size << ", value " << n;
    }
}

TEST(InstanceCropBilinear, ChannelsAreIndependent) {
    const Image<std::uint8_t> rgb = random_image<std::uint8_t>(64, 48, 3, 7);
    const CropBox box{-5.5, 3.25, 50};
    const Image<std::uint8_t> crop = crop_bilinear(rgb, box, 73);
    for (int c = 0; c < 3; ++c) {
        Image<std::uint8_t> plane = blank_image<std::uint8_t>(64, 48, 1);
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x) plane.at(x, y) = rgb.at(x, y, c);
        const Image<std::uint8_t> plane_crop = crop_bilinear(plane, box, 73);
        for (int y = 0; y < 73; ++y)
            for (int x = 0; x < 73; ++x)
                ASSERT_EQ(crop.at(x, y, c), plane_crop.at(x, y)) << c << " " << x << " " << y;
    }
}

TEST(InstanceCropBilinear, OddChannelCountsWork) {
    const Image<std::uint8_t> five = random_image<std::uint8_t>(30, 20, 5, 3);
    const Image<std::uint8_t> crop = crop_bilinear(five, {4, 2, 10}, 10);  // 1:1
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x)
            for (int c = 0; c < 5; ++c) ASSERT_EQ(crop.at(x, y, c), five.at(x + 4, y + 2, c));
}

// The convention written out plainly, per pixel, in doubles.
double bilinear_reference(const Image<std::uint8_t>& src, double px, double py, int c) {
    if (px < 0 || px >= src.width || py < 0 || py >= src.height) return 0;
    const double sx = px - 0.5, sy = py - 0.5;
    const int x = int(std::floor(sx)), y = int(std::floor(sy));
    const double fx = sx - x, fy = sy - y;
    auto at = [&](int xi, int yi) {
        return double(
            src.at(std::clamp(xi, 0, src.width - 1), std::clamp(yi, 0, src.height - 1), c));
    };
    return (at(x, y) * (1 - fx) + at(x + 1, y) * fx) * (1 - fy) +
           (at(x, y + 1) * (1 - fx) + at(x + 1, y + 1) * fx) * fy;
}

TEST(InstanceCropBilinear, MatchesTheFormulaOnNoiseAcrossTheBorders) {
    const Image<std::uint8_t> noise = random_image<std::uint8_t>(70, 50, 3, 11);
    for (const CropBox& box :
         {CropBox{-10.3, -7.9, 45.5}, CropBox{40.2, 20.6, 38}, CropBox{3.1, 2.7, 9}}) {
        const int out_size = 61;
        const Image<std::uint8_t> crop = crop_bilinear(noise, box, out_size);
        for (int j = 0; j < out_size; ++j)
            for (int i = 0; i < out_size; ++i)
                for (int c = 0; c < 3; ++c) {
                    const double px = box.x0 + (i + 0.5) * box.side / out_size;
                    const double py = box.y0 + (j + 0.5) * box.side / out_size;
                    // Rounding (0.5) plus weights quantised to 1/2048 (at most 255 / 2048).
                    ASSERT_LE(std::abs(crop.at(i, j, c) - bilinear_reference(noise, px, py, c)),
                              0.63)
                        << box.x0 << " " << i << " " << j << " " << c;
                }
    }
}

// ---- nearest ----

TEST(InstanceCropNearest, OneToOneIsAnExactCopyOfTheWindow) {
    const Image<std::uint16_t> nocs = random_image<std::uint16_t>(100, 80, 3, 1);
    const Image<std::uint8_t> rgb = random_image<std::uint8_t>(100, 80, 3, 2);
    const CropBox box{13, 7, 50};
    const Image<std::uint16_t> nocs_crop = crop_nearest(nocs, box, 50);
    const Image<std::uint8_t> rgb_crop = crop_bilinear(rgb, box, 50);
    ASSERT_EQ(nocs_crop.channels, 3);
    for (int y = 0; y < 50; ++y)
        for (int x = 0; x < 50; ++x)
            for (int c = 0; c < 3; ++c) {
                ASSERT_EQ(nocs_crop.at(x, y, c), nocs.at(13 + x, 7 + y, c));
                ASSERT_EQ(rgb_crop.at(x, y, c), rgb.at(13 + x, 7 + y, c));
            }
}

TEST(InstanceCropNearest, TwiceMagnifiedEachPixelBecomesATwoByTwoBlock) {
    const Image<std::uint8_t> mask = random_image<std::uint8_t>(60, 60, 1, 5);
    const Image<std::uint16_t> depth = random_image<std::uint16_t>(60, 60, 1, 6);
    const CropBox box{10, 20, 25};
    const Image<std::uint8_t> mask_crop = crop_nearest(mask, box, 50);
    const Image<std::uint16_t> depth_crop = crop_nearest(depth, box, 50);
    for (int y = 0; y < 50; ++y)
        for (int x = 0; x < 50; ++x) {
            ASSERT_EQ(mask_crop.at(x, y), mask.at(10 + x / 2, 20 + y / 2));
            ASSERT_EQ(depth_crop.at(x, y), depth.at(10 + x / 2, 20 + y / 2));
        }
}

// ---- outside the source ----

TEST(InstanceCropOutside, IsZeroInEveryResamplerOnTheSamePixels) {
    Image<std::uint8_t> rgb = blank_image<std::uint8_t>(40, 30, 3);
    std::fill(rgb.pixels.begin(), rgb.pixels.end(), 9);
    Image<std::uint16_t> depth = blank_image<std::uint16_t>(40, 30, 1);
    std::fill(depth.pixels.begin(), depth.pixels.end(), 4000);

    // Wholly outside: all zeros.
    const CropBox away{100, -80, 20};
    for (std::uint8_t value : crop_bilinear(rgb, away, 16).pixels) ASSERT_EQ(value, 0);
    for (std::uint16_t value : crop_nearest(depth, away, 16).pixels) ASSERT_EQ(value, 0);

    // Across the bottom-right corner: [30, 50) × [20, 40), 2 output pixels per source pixel.
    const CropBox corner{30, 20, 20};
    const Image<std::uint8_t> rgb_crop = crop_bilinear(rgb, corner, 40);
    const Image<std::uint16_t> depth_crop = crop_nearest(depth, corner, 40);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            const bool inside = x < 20 && y < 20;
            ASSERT_EQ(depth_crop.at(x, y), inside ? 4000 : 0) << x << " " << y;
            for (int c = 0; c < 3; ++c) ASSERT_EQ(rgb_crop.at(x, y, c), inside ? 9 : 0);
        }
}

TEST(InstanceCropOutside, BadInputThrows) {
    const Image<std::uint8_t> rgb = blank_image<std::uint8_t>(8, 8, 3);
    EXPECT_THROW(crop_bilinear(rgb, {0, 0, 0}, 8), Error);
    EXPECT_THROW(crop_bilinear(rgb, {0, 0, 8}, 0), Error);
    EXPECT_THROW(crop_nearest(rgb, {NAN, 0, 8}, 8), Error);
    EXPECT_THROW(cropped_intrinsics(Mat3::Identity(), {0, 0, -1}, 8), Error);
    Image<std::uint8_t> short_image = rgb;
    short_image.pixels.pop_back();
    EXPECT_THROW(crop_nearest(short_image, {0, 0, 8}, 8), Error);
}

}  // namespace
}  // namespace ov9d
