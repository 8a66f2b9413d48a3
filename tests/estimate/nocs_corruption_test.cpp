// Oracle NOCS corrupted on purpose: exactly round(fraction · n) outliers, uniform in [0, 1]³;
// Gaussian noise of the asked σ; the same key gives the same corruption.
#include <gtest/gtest.h>

#include <cmath>

#include "ov9d/estimate/nocs_corruption.h"

namespace ov9d {
namespace {

std::vector<Vec3> constant_points(int n) {
    return std::vector<Vec3>(n, Vec3(0.5, 0.5, 0.5));
}

TEST(CorruptNocs, ReplacesExactlyTheAskedFractionByUniformValues) {
    std::vector<Vec3> v = constant_points(1001);
    Rng rng(3);
    corrupt_nocs(&v, 0.0, 0.3, rng);
    int changed = 0;
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : v) {
        if (p == Vec3(0.5, 0.5, 0.5)) continue;
        ++changed;
        EXPECT_TRUE((p.array() >= 0).all() && (p.array() < 1).all());
        mean += p;
    }
    EXPECT_EQ(changed, 300);  // round(0.3 · 1001) = 300
    EXPECT_NEAR((mean / changed - Vec3::Constant(0.5)).norm(), 0, 0.05);
}

TEST(CorruptNocs, AddsNoiseOfTheAskedSigma) {
    std::vector<Vec3> v = constant_points(20000);
    Rng rng(4);
    corrupt_nocs(&v, 0.01, 0.0, rng);
    double sum2 = 0;
    for (const Vec3& p : v) sum2 += (p - Vec3::Constant(0.5)).squaredNorm();
    EXPECT_NEAR(std::sqrt(sum2 / (3.0 * v.size())), 0.01, 0.0002);
}

TEST(CorruptNocs, SameKeySameCorruption) {
    std::vector<Vec3> a = constant_points(100), b = a, c = a;
    Rng ra(9), rb(9), rc(10);
    corrupt_nocs(&a, 0.01, 0.5, ra);
    corrupt_nocs(&b, 0.01, 0.5, rb);
    corrupt_nocs(&c, 0.01, 0.5, rc);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
}

}  // namespace
}  // namespace ov9d
