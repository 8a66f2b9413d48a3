#include "ov9d/core/rng.h"

#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

namespace ov9d {
namespace {

TEST(Rng, SameKeySameStreamDifferentKeyDifferentStream) {
    Rng a(42, RngPurpose::Camera, 7, 3), b(42, RngPurpose::Camera, 7, 3);
    Rng c(42, RngPurpose::Camera, 7, 4), d(42, RngPurpose::Lights, 7, 3);
    std::vector<std::uint32_t> va, vb, vc, vd;
    for (int i = 0; i < 64; ++i) {
        va.push_back(a.next_u32());
        vb.push_back(b.next_u32());
        vc.push_back(c.next_u32());
        vd.push_back(d.next_u32());
    }
    EXPECT_EQ(va, vb);
    EXPECT_NE(va, vc);
    EXPECT_NE(va, vd);
}

TEST(Rng, HashKeysDependsOnOrder) {
    EXPECT_NE(hash_keys({1, 2}), hash_keys({2, 1}));
    EXPECT_NE(hash_keys({0}), hash_keys({0, 0}));
}

TEST(Rng, UniformMomentsAndRange) {
    Rng r(1234);
    double sum = 0, sum2 = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        double u = r.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
        sum2 += u * u;
    }
    EXPECT_NEAR(sum / n, 0.5, 0.005);
    EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 0.002);
}

TEST(Rng, BelowIsUniformOverSmallRange) {
    Rng r(99);
    int counts[6] = {0};
    for (int i = 0; i < 60000; ++i) ++counts[r.below(6)];
    for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

TEST(Rng, NormalHasUnitVariance) {
    Rng r(5);
    double sum = 0, sum2 = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        double x = r.normal();
        sum += x;
        sum2 += x * x;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.01);
    EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

}  // namespace
}  // namespace ov9d
