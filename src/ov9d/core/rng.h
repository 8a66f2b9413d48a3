// Counter-based randomness: every random number is a pure function of a key, so any frame, pixel
// or sample can be recomputed alone, in any order, on any thread or machine.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace ov9d {

// SplitMix64's finaliser: a bijective mix with full avalanche.
inline std::uint64_t mix64(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    x ^= x >> 31;
    return x;
}

// Hash of a sequence of keys (seed, scene, frame, purpose, …). Order matters.
inline std::uint64_t hash_keys(std::initializer_list<std::uint64_t> keys) {
    std::uint64_t h = 0x6a09e667f3bcc909ULL;
    for (std::uint64_t k : keys) h = mix64(h ^ mix64(k + 0x9e3779b97f4a7c15ULL));
    return h;
}

// FNV-1a of a name (an object, a scene folder), so keys follow names, not list positions.
inline std::uint64_t string_key(std::string_view name) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : name) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    return h;
}

// Purposes, so that two uses of the same (seed, scene, frame) never share a stream.
enum class RngPurpose : std::uint64_t {
    Camera = 1,
    Lights = 2,
    Background = 3,
    Layout = 4,
    PixelSamples = 5,
    Noise = 6,
    Ransac = 7,
    // Multi-object scenes (scene/multi_scene.h); keyed by scene index, then slot or capture.
    SceneObjects = 8,    // which objects and distractors stand in the scene
    SceneMaterials = 9,  // each object slot's roughness and specular level
    SceneRoom = 10,      // the room's texture
    SceneLights = 11,    // the ceiling panel and the point light
    Placement = 12,      // each slot's initial pose, per placement attempt
    Capture = 13,        // each capture's camera, per attempt
    // Training shards and splits (shard/).
    ShardOrder = 14,      // the order of scenes and of images within a shuffle window
    SplitInstances = 15,  // which instances of a known category are held out, per category
    SplitViews = 16,      // which views of a known instance are held out, per instance
};

// A small stream generator (PCG32 output on a 64-bit LCG state) seeded from a key hash.
// Cheap to create: make one per frame, pixel or task rather than sharing one.
class Rng {
  public:
    explicit Rng(std::uint64_t key) : state_(mix64(key) | 1ULL), inc_((mix64(~key) << 1) | 1ULL) {
        next_u32();
    }
    Rng(std::uint64_t seed, RngPurpose purpose, std::uint64_t a, std::uint64_t b = 0)
        : Rng(hash_keys({seed, static_cast<std::uint64_t>(purpose), a, b})) {}
    // Three keys after the purpose: (scene, slot or capture, attempt).
    Rng(std::uint64_t seed, RngPurpose purpose, std::uint64_t a, std::uint64_t b, std::uint64_t c)
        : Rng(hash_keys({seed, static_cast<std::uint64_t>(purpose), a, b, c})) {}

    std::uint32_t next_u32() {
        std::uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + inc_;
        std::uint32_t xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        std::uint32_t rot = static_cast<std::uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }
    std::uint64_t next_u64() { return (std::uint64_t(next_u32()) << 32) | next_u32(); }
    // Uniform in [0, 1), 53 bits.
    double uniform() { return (next_u64() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Uniform integer in [0, n), n > 0, unbiased.
    std::uint32_t below(std::uint32_t n) {
        std::uint32_t threshold = (0u - n) % n;
        for (;;) {
            std::uint32_t r = next_u32();
            if (r >= threshold) return r % n;
        }
    }
    // Standard normal (Box–Muller, one value per call; deterministic).
    double normal();

  private:
    std::uint64_t state_;
    std::uint64_t inc_;
};

}  // namespace ov9d
