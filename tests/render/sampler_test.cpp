// The pixel sampler's stratification, counted point by point: 2^m samples of a pixel's 2D draw
// form a (0,m,2)-net (every elementary box of area 2^−m holds exactly one point), the 4D draw's
// first and last pairs do too (its last pair to t = 1), and its four dimensions jointly form a
// (2,m,4)-net, the t-value of Sobol's first four dimensions. The byte tables agree with the
// direction-number recurrence bit by bit, and the bit reversal and the scramble's shortcut agree
// with their definitions.
#include "ov9d/render/sampler.h"

#include <functional>
#include <vector>

#include <gtest/gtest.h>

namespace ov9d {
namespace {

// Whether the points are a (t, m, s)-net in base 2 over the dimensions `dims`: every box
// ∏ [a_d 2^−k_d, (a_d + 1) 2^−k_d) with Σ k_d = m − t holds exactly 2^t points.
bool is_net(const std::vector<std::vector<double>>& points, const std::vector<int>& dims, int m,
            int t) {
    const int s = int(dims.size()), budget = m - t;
    std::vector<int> k(s, 0);
    // Every split of `budget` bits among the dimensions.
    std::function<bool(int, int)> splits = [&](int d, int left) -> bool {
        if (d == s - 1) {
            k[d] = left;
            std::vector<int> count(size_t(1) << budget, 0);
            for (const auto& p : points) {
                size_t cell = 0;
                for (int e = 0; e < s; ++e)
                    cell = (cell << k[e]) | size_t(p[dims[e]] * double(1 << k[e]));
                ++count[cell];
            }
            for (int c : count)
                if (c != (1 << t)) return false;
            return true;
        }
        for (int bits = 0; bits <= left; ++bits) {
            k[d] = bits;
            if (!splits(d + 1, left - bits)) return false;
        }
        return true;
    };
    return splits(0, budget);
}

std::vector<std::vector<double>> draws(std::uint64_t pixel, int n, bool four_d) {
    const PixelDimensionHashes hashes(hash_keys({7, 3, pixel}));
    std::vector<std::vector<double>> points;
    for (int s = 0; s < n; ++s) {
        PixelSampler sampler(hashes, std::uint32_t(s));
        if (four_d) {
            const Eigen::Vector4d u = sampler.next_4d();
            points.push_back({u[0], u[1], u[2], u[3]});
        } else {
            sampler.next_4d();  // the camera's draw; the next pair is a light or BSDF sample
            const Vec2 u = sampler.next_2d();
            points.push_back({u.x(), u.y()});
        }
    }
    return points;
}

TEST(PixelSampler, TwoDimensionalDrawsAreZeroNets) {
    for (std::uint64_t pixel = 0; pixel < 20; ++pixel)
        for (int m : {4, 6, 8}) EXPECT_TRUE(is_net(draws(pixel, 1 << m, false), {0, 1}, m, 0));
}

TEST(PixelSampler, TheFourDimensionalDrawIsStratifiedJointly) {
    for (std::uint64_t pixel = 0; pixel < 20; ++pixel)
        for (int m : {4, 6}) {
            const auto points = draws(pixel, 1 << m, true);
            EXPECT_TRUE(is_net(points, {0, 1}, m, 0)) << pixel << " " << m;
            EXPECT_TRUE(is_net(points, {2, 3}, m, 1)) << pixel << " " << m;
            EXPECT_TRUE(is_net(points, {0, 1, 2, 3}, m, 2)) << pixel << " " << m;
            // Not better than that: t = 1 fails for the four together.
            if (m == 6) {
                EXPECT_FALSE(is_net(points, {0, 1, 2, 3}, m, 1)) << pixel;
            }
        }
}

// A background-only camera ray draws next_2d where a traced one draws next_4d: the same
// position in the pixel either way, and the same dimensions consumed.
TEST(PixelSampler, TwoDimensionalDrawIsTheFourDimensionalDrawsFirstPair) {
    const PixelDimensionHashes hashes(hash_keys({1, 2, 3}));
    for (std::uint32_t s = 0; s < 256; ++s) {
        PixelSampler a(hashes, s), b(hashes, s);
        const Eigen::Vector4d full = a.next_4d();
        const Vec2 pair = b.next_2d();
        ASSERT_EQ(pair.x(), full[0]) << s;
        ASSERT_EQ(pair.y(), full[1]) << s;
        ASSERT_EQ(a.next_2d(), b.next_2d()) << s;
    }
}

TEST(PixelSampler, ByteTablesMatchTheDirectionNumberRecurrence) {
    // Dimension 1 by its recurrence v_{k+1} = v_k ^ (v_k >> 1) from v_1 = 2^31.
    const auto dim1 = [](std::uint32_t i) {
        std::uint32_t r = 0;
        for (std::uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
            if (i & 1u) r ^= v;
        return r;
    };
    for (std::uint32_t i = 0; i < 1u << 20; ++i) ASSERT_EQ(sobol_dim1(i), dim1(i)) << i;
    EXPECT_EQ(sobol_dim1(0xffffffffu), dim1(0xffffffffu));
    // Dimensions 2 and 3: their first points, from Joe and Kuo's tables by hand.
    EXPECT_EQ(kSobol(2, 1), 0x80000000u);  // m_1 = 1
    EXPECT_EQ(kSobol(2, 2), 0xc0000000u);  // m_2 = 3
    EXPECT_EQ(kSobol(2, 3), 0x40000000u);
    EXPECT_EQ(kSobol(3, 2), 0xc0000000u);  // m_2 = 3
    EXPECT_EQ(kSobol(3, 4), 0x20000000u);  // m_3 = 1
}

TEST(PixelSampler, BitReversalAndTheScrambledRadicalInverseMatchTheirDefinitions) {
    const auto reversed_bit_by_bit = [](std::uint32_t x) {
        std::uint32_t r = 0;
        for (int bit = 0; bit < 32; ++bit) r |= ((x >> bit) & 1u) << (31 - bit);
        return r;
    };
    std::uint64_t state = 12345;
    for (int k = 0; k < 100000; ++k) {
        const auto x = std::uint32_t(state = mix64(state)), seed = std::uint32_t(state >> 32);
        ASSERT_EQ(reverse_bits32(x), reversed_bit_by_bit(x)) << x;
        ASSERT_EQ(owen_scrambled_radical_inverse(x, seed), owen_scramble(reverse_bits32(x), seed))
            << x << " " << seed;
    }
    EXPECT_EQ(reverse_bits32(1u), 0x80000000u);
    EXPECT_EQ(reverse_bits32(0x12345678u), 0x1e6a2c48u);
}

}  // namespace
}  // namespace ov9d
