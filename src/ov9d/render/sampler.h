// Per-pixel sample points: Owen-scrambled Sobol (0,2)-sequence points, one independent
// dimension pair per use and a shuffled sample order per pixel and pair (Burley 2020's
// "shuffled scrambled Sobol"), and one 4D Sobol point where two pairs must be stratified
// jointly (the camera ray's position in the pixel with its first light sample). Every value is
// a pure function of (key, sample index, dimension), so a pixel's samples never depend on which
// thread or tile draws them.
#pragma once

#include <cstdint>

#include "ov9d/core/rng.h"
#include "ov9d/core/transform.h"

namespace ov9d {

inline std::uint32_t reverse_bits32(std::uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    return __builtin_bswap32(x);  // the bytes' order: one instruction for the last two steps
}

// A hash that only lets higher bits depend on lower ones (Laine–Karras); applied to the
// bit-reversed value it is a nested uniform (Owen) scramble.
inline std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}
inline std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
    return reverse_bits32(laine_karras_permutation(reverse_bits32(x), seed));
}
// owen_scramble(reverse_bits32(i), seed), the scrambled van der Corput point of index i, without
// reversing i twice (sampling draws one per dimension of every sample).
inline std::uint32_t owen_scrambled_radical_inverse(std::uint32_t i, std::uint32_t seed) {
    return reverse_bits32(laine_karras_permutation(i, seed));
}

// Sobol dimensions 1, 2 and 3 (dimension 0 is the bit-reversed index): Joe and Kuo's primitive
// polynomials x + 1, x² + x + 1 and x³ + x + 1 with initial direction numbers 1; 1, 3; 1, 3, 1.
// A point is the XOR of its generator matrix's columns for the index's set bits, looked up a
// byte at a time: every sample of every pixel draws these.
class SobolTables {
  public:
    constexpr SobolTables() : bytes_() {
        std::uint32_t m[3][33] = {{0, 1}, {0, 1, 3}, {0, 1, 3, 1}};
        for (int i = 2; i <= 32; ++i) m[0][i] = (2 * m[0][i - 1]) ^ m[0][i - 1];
        for (int i = 3; i <= 32; ++i) m[1][i] = (2 * m[1][i - 1]) ^ (4 * m[1][i - 2]) ^ m[1][i - 2];
        for (int i = 4; i <= 32; ++i) m[2][i] = (4 * m[2][i - 2]) ^ (8 * m[2][i - 3]) ^ m[2][i - 3];
        for (int d = 0; d < 3; ++d)
            for (int k = 0; k < 4; ++k)
                for (int b = 0; b < 256; ++b) {
                    std::uint32_t r = 0;
                    for (int bit = 0; bit < 8; ++bit)
                        if (b & (1 << bit)) r ^= m[d][8 * k + bit + 1] << (31 - (8 * k + bit));
                    bytes_[d][k][b] = r;
                }
    }
    // Dimension `dim` (1, 2 or 3) of point i.
    std::uint32_t operator()(int dim, std::uint32_t i) const {
        const auto& t = bytes_[dim - 1];
        return t[0][i & 0xffu] ^ t[1][(i >> 8) & 0xffu] ^ t[2][(i >> 16) & 0xffu] ^ t[3][i >> 24];
    }

  private:
    std::uint32_t bytes_[3][4][256];
};
inline constexpr SobolTables kSobol{};

inline std::uint32_t sobol_dim1(std::uint32_t i) {
    return kSobol(1, i);
}

inline double to_unit(std::uint32_t x) {
    return (x >> 8) * 0x1.0p-24;
}  // [0, 1)

// The per-dimension scrambling seeds of one pixel, hash_keys({key, dimension}): the same for
// every sample of the pixel, so they are computed once per pixel rather than once per sample.
class PixelDimensionHashes {
  public:
    static constexpr int kCached = 64;  // dimensions beyond are hashed on demand
    explicit PixelDimensionHashes(std::uint64_t key) : key_(key) {
        for (int d = 0; d < kCached; ++d) hashes_[d] = hash_keys({key, std::uint64_t(d)});
    }
    std::uint64_t operator()(std::uint64_t dimension) const {
        return dimension < kCached ? hashes_[dimension] : hash_keys({key_, dimension});
    }

  private:
    std::uint64_t key_;
    std::uint64_t hashes_[kCached];
};

class PixelSampler {
  public:
    // `hashes` identifies the pixel of a frame (seed, frame, x, y); `sample` the sample index.
    PixelSampler(const PixelDimensionHashes& hashes, std::uint32_t sample)
        : hashes_(hashes), sample_(sample) {}

    // A 2D point: the first two dimensions of next_4d()'s point, bit for bit.
    Vec2 next_2d() { return first_pair(start()); }
    // Four dimensions of one Sobol point: the 2D projections (0, 1) and (2, 3) are each
    // stratified as next_2d's are, and the four are stratified jointly as well, which padding
    // two independent 2D draws would not be.
    Eigen::Vector4d next_4d() {
        const Draw d = start();
        const Vec2 first = first_pair(d);
        const std::uint64_t h2 = mix64(d.hash);
        return {first.x(), first.y(),
                to_unit(owen_scramble(kSobol(2, d.index), std::uint32_t(h2 >> 32))),
                to_unit(owen_scramble(kSobol(3, d.index), std::uint32_t(mix64(h2))))};
    }
    double next_1d() {
        const Draw d = start();
        return to_unit(owen_scrambled_radical_inverse(d.index, std::uint32_t(d.hash >> 32)));
    }

  private:
    // One dimension's draw: its scrambling hash and the sample's shuffled index.
    struct Draw {
        std::uint64_t hash;
        std::uint32_t index;
    };
    Draw start() {
        const std::uint64_t h = hashes_(dimension_++);
        return {h, owen_scramble(sample_, std::uint32_t(h))};
    }
    static Vec2 first_pair(const Draw& d) {
        return {to_unit(owen_scrambled_radical_inverse(d.index, std::uint32_t(d.hash >> 32))),
                to_unit(owen_scramble(sobol_dim1(d.index), std::uint32_t(mix64(d.hash))))};
    }

    const PixelDimensionHashes& hashes_;
    std::uint32_t sample_;
    std::uint64_t dimension_ = 0;
};

}  // namespace ov9d
