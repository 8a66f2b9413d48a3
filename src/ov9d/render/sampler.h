// Per-pixel sample points: Owen-scrambled Sobol (0,2)-sequence points, one independent
// dimension pair per use and a shuffled sample order per pixel and pair (Burley 2020's
// "shuffled scrambled Sobol"). Every value is a pure function of (key, sample index, dimension),
// so a pixel's samples never depend on which thread or tile draws them.
#pragma once

#include <cstdint>

#include "ov9d/core/rng.h"
#include "ov9d/core/transform.h"

namespace ov9d {

inline std::uint32_t reverse_bits32(std::uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

// A hash that only lets higher bits depend on lower ones (Laine–Karras); applied to the
// bit-reversed value it is a nested uniform (Owen) scramble.
inline std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
    x = reverse_bits32(x);
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return reverse_bits32(x);
}

// Second Sobol dimension (the first is the bit-reversed index).
inline std::uint32_t sobol_dim1(std::uint32_t i) {
    std::uint32_t r = 0;
    for (std::uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
        if (i & 1u) r ^= v;
    return r;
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

    Vec2 next_2d() {
        const std::uint64_t h = hashes_(dimension_++);
        const std::uint32_t index = owen_scramble(sample_, std::uint32_t(h));
        const std::uint32_t x = owen_scramble(reverse_bits32(index), std::uint32_t(h >> 32));
        const std::uint32_t y = owen_scramble(sobol_dim1(index), std::uint32_t(mix64(h)));
        return {to_unit(x), to_unit(y)};
    }
    double next_1d() {
        const std::uint64_t h = hashes_(dimension_++);
        const std::uint32_t index = owen_scramble(sample_, std::uint32_t(h));
        return to_unit(owen_scramble(reverse_bits32(index), std::uint32_t(h >> 32)));
    }

  private:
    const PixelDimensionHashes& hashes_;
    std::uint32_t sample_;
    std::uint64_t dimension_ = 0;
};

}  // namespace ov9d
