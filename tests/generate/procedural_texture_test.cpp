// The room's procedural textures, by their statistics: a checker of exactly two colours in equal
// amounts and whole squares, value noise of the expected mean and spread that wraps without a
// seam, tiles whose grout covers exactly the fraction their layout implies, wood grain with the
// asked number of lines; all the same texels from the same parameters.
#include "ov9d/generate/procedural_texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "ov9d/core/error.h"
#include "ov9d/render/color.h"

namespace ov9d {
namespace {

ProceduralTextureParams params(ProceduralKind kind, int period, int size_px = 512) {
    ProceduralTextureParams p;
    p.kind = kind;
    p.period = period;
    p.size_px = size_px;
    p.color_a = Vec3(0.1, 0.2, 0.3);
    p.color_b = Vec3(0.7, 0.6, 0.5);
    p.noise_seed = 12345;
    return p;
}

using Rgb8 = std::tuple<int, int, int>;

Rgb8 texel(const Texture& t, int x, int y) {
    const size_t i = (size_t(y) * t.width + x) * 3;
    return {t.texels[i], t.texels[i + 1], t.texels[i + 2]};
}

Rgb8 encoded(const Vec3& linear) {
    return {encode_srgb8(float(linear.x())), encode_srgb8(float(linear.y())),
            encode_srgb8(float(linear.z()))};
}

// Channel 0 of texel (x, y), linear.
double linear_red(const Texture& t, int x, int y) {
    return srgb8_to_linear(t.texels[(size_t(y) * t.width + x) * 3]);
}

TEST(ProceduralTexture, SameParametersSameTexels) {
    for (ProceduralKind kind : {ProceduralKind::Checker, ProceduralKind::Noise,
                                ProceduralKind::Tiles, ProceduralKind::Wood}) {
        SCOPED_TRACE(procedural_kind_name(kind));
        ProceduralTextureParams p = params(kind, 4, 128);
        p.grout_fraction = 0.05;
        p.turbulence = 1;
        const Texture a = procedural_texture(p), b = procedural_texture(p);
        EXPECT_EQ(a.texels, b.texels);
        EXPECT_EQ(a.channels, 3);
        EXPECT_EQ(a.wrap_u, TextureWrap::Repeat);
        EXPECT_EQ(a.texels.size(), size_t(a.width) * a.height * 3);
        // The seed moves the noise, the tiles' shades and the grain; a checker has none.
        p.noise_seed = 54321;
        EXPECT_EQ(procedural_texture(p).texels == a.texels, kind == ProceduralKind::Checker);
    }
}

TEST(ProceduralTexture, CheckerHasTwoColoursInEqualAmounts) {
    const Texture t = procedural_texture(params(ProceduralKind::Checker, 4));
    ASSERT_EQ(t.width, 512);
    ASSERT_EQ(t.height, 512);
    std::map<Rgb8, int> counts;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) ++counts[texel(t, x, y)];
    ASSERT_EQ(counts.size(), 2u);
    const Rgb8 a = encoded(Vec3(0.1, 0.2, 0.3)), b = encoded(Vec3(0.7, 0.6, 0.5));
    EXPECT_EQ(counts[a], 512 * 512 / 2);
    EXPECT_EQ(counts[b], 512 * 512 / 2);
    // Squares of 128 texels, colour a at the origin.
    EXPECT_EQ(texel(t, 0, 0), a);
    EXPECT_EQ(texel(t, 127, 127), a);
    EXPECT_EQ(texel(t, 128, 0), b);
    EXPECT_EQ(texel(t, 0, 128), b);
    EXPECT_EQ(texel(t, 128, 128), a);
    EXPECT_EQ(texel(t, 511, 0), b);  // so the repeat continues the pattern

    // A period that does not divide the size: the largest multiple of it, whole squares.
    const Texture six = procedural_texture(params(ProceduralKind::Checker, 6));
    EXPECT_EQ(six.width, 510);
    EXPECT_EQ(texel(six, 84, 0), a);
    EXPECT_EQ(texel(six, 85, 0), b);
}

TEST(ProceduralTexture, NoiseHasTheExpectedMeanAndSpreadAndNoSeam) {
    double mean_sum = 0, sd_sum = 0;
    constexpr int kSeeds = 8;
    for (int s = 0; s < kSeeds; ++s) {
        ProceduralTextureParams p = params(ProceduralKind::Noise, 8, 256);
        p.color_a = Vec3::Zero();
        p.color_b = Vec3::Ones();
        p.noise_seed = std::uint64_t(s) * 7919 + 1;
        const Texture t = procedural_texture(p);
        double sum = 0, sum_sq = 0, interior_step = 0, seam_step = 0;
        for (int y = 0; y < t.height; ++y)
            for (int x = 0; x < t.width; ++x) {
                const double v = linear_red(t, x, y);
                sum += v;
                sum_sq += v * v;
                const double left = linear_red(t, (x + t.width - 1) % t.width, y);
                const double up = linear_red(t, x, (y + t.height - 1) % t.height);
                const double step = std::max(std::abs(v - left), std::abs(v - up));
                if (x == 0 || y == 0)
                    seam_step = std::max(seam_step, step);
                else
                    interior_step = std::max(interior_step, step);
            }
        const double n = double(t.width) * t.height, mean = sum / n;
        mean_sum += mean;
        sd_sum += std::sqrt(sum_sq / n - mean * mean);
        // Periodic lattices: across the wrap it changes no faster than anywhere else.
        EXPECT_LE(seam_step, interior_step * 1.01 + 2e-3) << s;
    }
    // Fractal value noise of uniform lattice values: mean 1/2; the spread of 4 octaves
    // (amplitudes 1, 1/2, 1/4, 1/8, normalised) about 0.12, far below a uniform texel's 0.29.
    EXPECT_NEAR(mean_sum / kSeeds, 0.5, 0.05);
    EXPECT_GT(sd_sum / kSeeds, 0.07);
    EXPECT_LT(sd_sum / kSeeds, 0.18);
}

TEST(ProceduralTexture, TilesGroutCoversItsFraction) {
    ProceduralTextureParams p = params(ProceduralKind::Tiles, 4, 256);
    p.grout_fraction = 0.0625;  // 4 texels of a 64-texel pitch
    const Texture t = procedural_texture(p);
    ASSERT_EQ(t.width, 256);
    const Rgb8 grout = encoded(p.color_b);
    int grout_texels = 0;
    std::set<Rgb8> tile_colors;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            const Rgb8 c = texel(t, x, y);
            const bool in_grout = x % 64 < 4 || y % 64 < 4;
            EXPECT_EQ(c == grout, in_grout) << x << ", " << y;
            grout_texels += c == grout;
            if (!in_grout) {
                tile_colors.insert(c);
                // One shade per tile: the same as the tile's first texel.
                ASSERT_EQ(c, texel(t, x / 64 * 64 + 4, y / 64 * 64 + 4));
                // Within ±8% of colour_a.
                const double red = linear_red(t, x, y);
                ASSERT_GT(red, 0.1 * 0.92 - 0.004);
                ASSERT_LT(red, 0.1 * 1.08 + 0.004);
            }
        }
    // 1 − (60 / 64)² of the texture.
    EXPECT_EQ(grout_texels, 256 * 256 - 16 * 60 * 60);
    EXPECT_DOUBLE_EQ(double(grout_texels) / (256 * 256), 1 - (60.0 / 64) * (60.0 / 64));
    EXPECT_GT(tile_colors.size(), 8u);  // the 16 tiles are shaded apart
    // A sliver of grout still shows; none is none.
    p.grout_fraction = 0.001;
    EXPECT_EQ(texel(procedural_texture(p), 0, 10), grout);
    p.grout_fraction = 0;
    EXPECT_NE(texel(procedural_texture(p), 0, 10), grout);
}

TEST(ProceduralTexture, WoodHasItsGrainLines) {
    ProceduralTextureParams p = params(ProceduralKind::Wood, 8, 512);
    p.turbulence = 0;
    const Texture straight = procedural_texture(p);
    int dark = 0;
    for (int y = 0; y < 512; ++y)
        for (int x = 0; x < 512; ++x) {
            // Straight grain: rows are constant, and repeat every 512 / 8 rows.
            ASSERT_EQ(texel(straight, x, y), texel(straight, 0, y));
            ASSERT_EQ(texel(straight, x, y), texel(straight, x, (y + 64) % 512));
            dark += linear_red(straight, x, y) > 0.4;  // nearer colour_b than colour_a
        }
    // (1/2 + cos(2πs)/2)⁴ > 1/2 on a fraction acos(2·2^(−1/4) − 1) / π = 0.2609 of each line
    // spacing.
    EXPECT_NEAR(dark / (512.0 * 512.0), std::acos(2 * std::pow(0.5, 0.25) - 1) / M_PI, 2.0 / 64);
    // The darkest rows are on the lines: v = k / 8.
    EXPECT_GT(linear_red(straight, 0, 0), 0.69);
    EXPECT_LT(linear_red(straight, 0, 32), 0.11);

    p.turbulence = 2;
    const Texture wavy = procedural_texture(p);
    int rows_varying = 0;
    for (int y = 0; y < 512; ++y) {
        bool varies = false;
        for (int x = 1; x < 512 && !varies; ++x) varies = texel(wavy, x, y) != texel(wavy, 0, y);
        rows_varying += varies;
    }
    EXPECT_GT(rows_varying, 400);
}

TEST(ProceduralTexture, ImpossibleParametersAreRefused) {
    EXPECT_THROW(procedural_texture(params(ProceduralKind::Checker, 3)), Error);
    EXPECT_THROW(procedural_texture(params(ProceduralKind::Noise, 0)), Error);
    EXPECT_THROW(procedural_texture(params(ProceduralKind::Tiles, 600, 512)), Error);
}

TEST(ProceduralTexture, TheRecipesTexturesAreOfModestSize) {
    const MultiRecipe recipe = parse_multi_recipe(parse_json("{}", "r.json"), "r.json");
    std::set<int> sides;
    for (int s = 0; s < 400; ++s) {
        const ProceduralTextureParams p =
            sample_multi_scene(recipe, 10, 0, 1, s).room_texture.procedural;
        sides.insert(procedural_texture_side(p));
    }
    EXPECT_GE(*sides.begin(), 500);
    EXPECT_EQ(*sides.rbegin(), 512);
}

}  // namespace
}  // namespace ov9d
