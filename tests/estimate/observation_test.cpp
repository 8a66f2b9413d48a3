// Back-projection of an instance's pixels: pixel centres at their depth (docs/conventions.md's
// pixel convention), only where mask, depth and NOCS all are, and sizes that disagree refused.
#include <gtest/gtest.h>

#include <cmath>

#include "ov9d/core/error.h"
#include "ov9d/estimate/observation.h"

namespace ov9d {
namespace {

TEST(ObserveInstance, BackProjectsPixelCentresAtTheirDepth) {
    DepthImage depth{4, 3, 1, std::vector<std::uint16_t>(12, 0)};
    MaskImage mask{4, 3, 1, std::vector<std::uint8_t>(12, 0)};
    depth.at(1, 2) = 5000;  // 500 mm at depth_scale 0.1
    depth.at(3, 0) = 2500;
    mask.at(1, 2) = mask.at(3, 0) = mask.at(0, 0) = 255;  // (0, 0) has no depth
    Mat3 K;
    K << 100, 0, 2, 0, 50, 1.5, 0, 0, 1;
    const InstanceObservation obs = observe_instance(depth, 0.1, K, mask, nullptr);
    EXPECT_EQ(obs.mask_pixels, 3);
    EXPECT_EQ(obs.depth_pixels, 2);
    ASSERT_EQ(obs.points_cam_mm.size(), 2u);
    // Row 0 first: pixel (3, 0) → ((3.5 − 2) / 100 · 250, (0.5 − 1.5) / 50 · 250, 250).
    EXPECT_NEAR((obs.points_cam_mm[0] - Vec3(3.75, -5, 250)).norm(), 0, 1e-12);
    EXPECT_NEAR((obs.points_cam_mm[1] - Vec3(-2.5, 10, 500)).norm(), 0, 1e-12);
    EXPECT_TRUE(obs.nocs01.empty());
}

TEST(ObserveInstance, KeepsOnlyPixelsWithAFiniteNonZeroNocs) {
    DepthImage depth{3, 1, 1, {1000, 1000, 1000}};
    MaskImage mask{3, 1, 1, {255, 255, 255}};
    NocsImage nocs{3, 1, 3, {0.2f, 0.3f, 0.4f, 0, 0, 0, NAN, 0.5f, 0.5f}};
    const InstanceObservation obs = observe_instance(depth, 1.0, Mat3::Identity(), mask, &nocs);
    ASSERT_EQ(obs.points_cam_mm.size(), 1u);
    EXPECT_EQ(obs.nocs01[0], Vec3(0.2f, 0.3f, 0.4f));
    EXPECT_EQ(obs.missing_nocs, 1);
    EXPECT_EQ(obs.nonfinite_nocs, 1);
}

TEST(ObserveInstance, RefusesMapsOfAnotherSize) {
    DepthImage depth{4, 3, 1, std::vector<std::uint16_t>(12, 0)};
    MaskImage small{2, 2, 1, std::vector<std::uint8_t>(4, 0)};
    NocsImage nocs{4, 2, 3, std::vector<float>(24, 0)};
    MaskImage mask{4, 3, 1, std::vector<std::uint8_t>(12, 0)};
    try {
        observe_instance(depth, 1, Mat3::Identity(), small, nullptr);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "mask_visib is 2x2, the depth image 4x3");
    }
    try {
        observe_instance(depth, 1, Mat3::Identity(), mask, &nocs);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_STREQ(
            e.what(),
            "the NOCS map is 4x2 with 3 channels, the depth image 4x3 (3 channels needed)");
    }
}

TEST(NocsImageFromPng, DividesBy65535AndKeepsZero) {
    Image<std::uint16_t> png{1, 1, 3, {0, 65535, 32768}};
    const NocsImage n = nocs_image_from_png(png);
    EXPECT_EQ(n.pixels[0], 0.0f);
    EXPECT_EQ(n.pixels[1], 1.0f);
    EXPECT_FLOAT_EQ(n.pixels[2], 32768.0f / 65535.0f);
}

}  // namespace
}  // namespace ov9d
