#include "ov9d/generate/procedural_texture.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/core/rng.h"
#include "ov9d/render/color.h"

namespace ov9d {

namespace {

constexpr int kNoiseOctaves = 4;
constexpr int kWoodNoiseCells = 4;
constexpr double kTileJitter = 0.08;
// Distinguishes the wood's displacement lattice from the noise texture's of the same seed.
constexpr std::uint64_t kWoodLattice = 0x776f6f64;  // "wood"
constexpr std::uint64_t kTileLattice = 0x74696c65;  // "tile"

// Uniform in [0, 1) at a lattice point: a pure function of its keys.
double lattice(std::uint64_t seed, std::uint64_t octave, int i, int j) {
    return (hash_keys({seed, octave, std::uint64_t(i), std::uint64_t(j)}) >> 11) * 0x1.0p-53;
}

double fade(double t) {
    return t * t * t * (t * (6 * t - 15) + 10);
}

// Value noise of one octave at (u, v) ∈ [0, 1)², periodic with `cells` cells per side.
double value_noise(std::uint64_t seed, std::uint64_t octave, int cells, double u, double v) {
    const double fx = u * cells, fy = v * cells;
    const int i0 = int(std::floor(fx)), j0 = int(std::floor(fy));
    const double tx = fade(fx - i0), ty = fade(fy - j0);
    const auto at = [&](int i, int j) {
        return lattice(seed, octave, ((i % cells) + cells) % cells, ((j % cells) + cells) % cells);
    };
    const double top = at(i0, j0) + tx * (at(i0 + 1, j0) - at(i0, j0));
    const double bottom = at(i0, j0 + 1) + tx * (at(i0 + 1, j0 + 1) - at(i0, j0 + 1));
    return top + ty * (bottom - top);
}

// Octaves of doubling frequency and halving amplitude, normalised to [0, 1].
double fractal_noise(std::uint64_t seed, int cells, int octaves, double u, double v) {
    double sum = 0, amplitude = 1, total = 0;
    for (int o = 0; o < octaves; ++o) {
        sum += amplitude * value_noise(seed, std::uint64_t(o), cells << o, u, v);
        total += amplitude;
        amplitude *= 0.5;
    }
    return sum / total;
}

Vec3 mix(const Vec3& a, const Vec3& b, double t) {
    return a + t * (b - a);
}

// The linear colour of texel (x, y) of a `side`-texel texture.
Vec3 texel_color(const ProceduralTextureParams& p, int side, int x, int y) {
    const double u = (x + 0.5) / side, v = (y + 0.5) / side;
    switch (p.kind) {
        case ProceduralKind::Checker: {
            const int square = side / p.period;
            return ((x / square + y / square) % 2 == 0) ? p.color_a : p.color_b;
        }
        case ProceduralKind::Noise:
            return mix(p.color_a, p.color_b,
                       fractal_noise(p.noise_seed, p.period, kNoiseOctaves, u, v));
        case ProceduralKind::Tiles: {
            const int pitch = side / p.period;
            const int grout =
                p.grout_fraction > 0 ? std::max(1, int(std::lround(p.grout_fraction * pitch))) : 0;
            if (x % pitch < grout || y % pitch < grout) return p.color_b;
            const double h = lattice(p.noise_seed ^ kTileLattice, 0, x / pitch, y / pitch);
            return (p.color_a * (1 + kTileJitter * (2 * h - 1))).cwiseMin(1.0);
        }
        case ProceduralKind::Wood: {
            const double displacement =
                2 * fractal_noise(p.noise_seed ^ kWoodLattice, kWoodNoiseCells, 2, u, v) - 1;
            const double s = v * p.period + p.turbulence * displacement;
            // Dark on the grain lines (s whole), light between them.
            const double line = std::pow(0.5 + 0.5 * std::cos(2 * M_PI * s), 4);
            return mix(p.color_a, p.color_b, line);
        }
    }
    return p.color_a;
}

}  // namespace

int procedural_texture_side(const ProceduralTextureParams& p) {
    if (p.kind == ProceduralKind::Checker || p.kind == ProceduralKind::Tiles)
        return p.period > 0 ? p.size_px / p.period * p.period : 0;
    return p.size_px;
}

Texture procedural_texture(const ProceduralTextureParams& p) {
    const std::string name = std::string("procedural ") + procedural_kind_name(p.kind);
    if (p.period < 1 || (p.kind == ProceduralKind::Checker && p.period % 2 != 0))
        throw Error(name, "period " + std::to_string(p.period) +
                              " is not a whole number of repeats (checker: even)");
    const int side = procedural_texture_side(p);
    if (side < 1 || side > 4096)
        throw Error(name, "side of " + std::to_string(side) + " texels is outside [1, 4096]");
    Texture t;
    t.source = name;
    t.width = t.height = side;
    t.channels = 3;
    t.texels.resize(size_t(side) * side * 3);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const Vec3 c = texel_color(p, side, x, y);
            for (int k = 0; k < 3; ++k)
                t.texels[(size_t(y) * side + x) * 3 + size_t(k)] = encode_srgb8(float(c[k]));
        }
    return t;
}

}  // namespace ov9d
