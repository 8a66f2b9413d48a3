// Texture filtering and wrapping, on a 2×2 texture whose values are known.
#include "ov9d/render/texture_lookup.h"

#include <gtest/gtest.h>

#include "ov9d/render/color.h"

namespace ov9d {
namespace {

// Texels: (0,0)=0, (1,0)=100, (0,1)=200, (1,1)=40 in channel 0; grey.
Texture two_by_two(TextureWrap wrap) {
    Texture t;
    t.width = t.height = 2;
    t.channels = 1;
    t.texels = {0, 100, 200, 40};
    t.wrap_u = t.wrap_v = wrap;
    return t;
}

float at(const Texture& t, float u, float v) {
    return texture_bilinear(t, {u, v})[0] * 255.0f;
}

TEST(TextureLookup, TexelCentresReturnTexelsAndMidpointsAverage) {
    const Texture t = two_by_two(TextureWrap::Clamp);
    EXPECT_NEAR(at(t, 0.25f, 0.25f), 0, 1e-3);
    EXPECT_NEAR(at(t, 0.75f, 0.25f), 100, 1e-3);
    EXPECT_NEAR(at(t, 0.25f, 0.75f), 200, 1e-3);  // v grows downwards: row 1
    EXPECT_NEAR(at(t, 0.75f, 0.75f), 40, 1e-3);
    EXPECT_NEAR(at(t, 0.5f, 0.25f), 50, 1e-3);
    EXPECT_NEAR(at(t, 0.5f, 0.5f), (0 + 100 + 200 + 40) / 4.0, 1e-3);
}

TEST(TextureLookup, WrapModes) {
    // u = 1.25 is texel 0 again when repeating, the last texel when clamping, texel 1 mirrored.
    EXPECT_NEAR(at(two_by_two(TextureWrap::Repeat), 1.25f, 0.25f), 0, 1e-3);
    EXPECT_NEAR(at(two_by_two(TextureWrap::Clamp), 1.25f, 0.25f), 100, 1e-3);
    EXPECT_NEAR(at(two_by_two(TextureWrap::Mirror), 1.25f, 0.25f), 100, 1e-3);
    EXPECT_NEAR(at(two_by_two(TextureWrap::Mirror), 1.75f, 0.25f), 0, 1e-3);
    EXPECT_NEAR(at(two_by_two(TextureWrap::Repeat), -0.25f, 0.25f), 100, 1e-3);
    // Between the last and the first texel, repeat blends across the seam; clamp does not.
    EXPECT_NEAR(at(two_by_two(TextureWrap::Repeat), 1.0f, 0.25f), 50, 1e-3);
    EXPECT_NEAR(at(two_by_two(TextureWrap::Clamp), 1.0f, 0.25f), 100, 1e-3);
    // Far-away and non-finite UVs stay defined.
    EXPECT_TRUE(texture_bilinear(two_by_two(TextureWrap::Repeat), {3e9f, -7e9f}).allFinite());
    EXPECT_TRUE(texture_bilinear(two_by_two(TextureWrap::Repeat), {NAN, 0.5f}).allFinite());
}

TEST(TextureLookup, BaseColourIsDecodedFromSrgbBeforeFiltering) {
    Texture t;
    t.width = 2;
    t.height = 1;
    t.channels = 3;
    t.texels = {0, 0, 0, 255, 255, 255};
    // Halfway between black and white: linear 0.5 (filtering after decoding), not sRGB 0.5.
    const Eigen::Vector4f mid = texture_bilinear_srgb(t, {0.5f, 0.5f});
    EXPECT_NEAR(mid[0], 0.5f, 1e-6);
    EXPECT_NEAR(texture_bilinear_srgb(t, {0.75f, 0.5f})[1], 1.0f, 1e-6);
    EXPECT_NEAR(srgb8_to_linear(188), 0.5029f, 1e-3);  // sRGB 188 ≈ linear 0.5
}

TEST(TextureLookup, BrokenTextureIsWhiteNotACrash) {
    Texture t;
    t.width = 4;
    t.height = 4;
    t.channels = 3;  // but no texels
    EXPECT_EQ(texture_bilinear(t, {0.5f, 0.5f}), Eigen::Vector4f(1, 1, 1, 1));
}

}  // namespace
}  // namespace ov9d
