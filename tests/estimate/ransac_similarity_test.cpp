// Umeyama inside RANSAC against correspondences made from a known similarity: exact recovery
// with gross outliers (which the public aligning.py does not reject), the adaptive iteration
// count, degenerate inputs, and determinism in the key.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "ov9d/estimate/nocs_fit.h"
#include "ov9d/estimate/ransac_similarity.h"

namespace ov9d {
namespace {

struct Correspondences {
    std::vector<Vec3> src, dst;
    std::set<int> outliers;
};

const SimilarityTransform kTruth{180.0, axis_angle(Vec3(1, -2, 0.5), 2.1), Vec3(30, -40, 900)};

// n points of an ellipsoid's surface in NOCS-like units, a fraction of them matched with
// random points instead (gross outliers, far from where they belong).
Correspondences make(int n, double outlier_fraction, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    Correspondences c;
    for (int i = 0; i < n; ++i) {
        Vec3 d(u(gen), u(gen), u(gen));
        const Vec3 p = d.normalized().cwiseProduct(Vec3(0.4, 0.25, 0.15));
        c.src.push_back(p);
        c.dst.push_back(kTruth * p);
    }
    const int k = int(std::lround(outlier_fraction * n));
    while (int(c.outliers.size()) < k) {
        const int i = int(gen() % n);
        if (!c.outliers.insert(i).second) continue;
        c.src[i] = Vec3(u(gen), u(gen), u(gen)) * 0.5;  // a wrong NOCS for that pixel
        if ((kTruth * c.src[i] - c.dst[i]).norm() < 40) c.src[i] = -c.src[i];
    }
    return c;
}

double rotation_error_deg(const Mat3& a, const Mat3& b) {
    return rotation_angle(a.transpose() * b) * 180.0 / M_PI;
}

TEST(FitSimilarity, RecoversAnExactSimilarityFromAllPoints) {
    const Correspondences c = make(200, 0.0, 1);
    SimilarityTransform m;
    ASSERT_TRUE(fit_similarity(c.src, c.dst, {}, &m));
    EXPECT_NEAR(m.s, kTruth.s, 1e-9);
    EXPECT_LT(rotation_error_deg(m.R, kTruth.R), 1e-9);
    EXPECT_LT((m.t - kTruth.t).norm(), 1e-9);
}

TEST(FitSimilarity, RefusesCoincidentPoints) {
    const std::vector<Vec3> same(5, Vec3(0.1, 0.2, 0.3));
    SimilarityTransform m;
    EXPECT_FALSE(fit_similarity(same, same, {}, &m));
    EXPECT_FALSE(fit_similarity(same, same, {0, 1}, &m));  // fewer than 3
}

TEST(RansacSimilarity, RejectsThirtyPercentGrossOutliersExactly) {
    const Correspondences c = make(5000, 0.3, 2);
    Rng rng(77);
    RansacOptions options;
    const RansacResult r = ransac_similarity(c.src, c.dst, options, rng);
    ASSERT_TRUE(r.ok()) << r.detail;
    EXPECT_NEAR(r.dst_from_src.s, kTruth.s, 1e-9 * kTruth.s);
    EXPECT_LT(rotation_error_deg(r.dst_from_src.R, kTruth.R), 1e-7);
    EXPECT_LT((r.dst_from_src.t - kTruth.t).norm(), 1e-7);
    // The inliers are exactly the points that were not replaced.
    ASSERT_EQ(r.inliers.size(), std::size_t(3500));
    for (int i : r.inliers) EXPECT_EQ(c.outliers.count(i), 0u) << i;
    // 0.999 confidence at 70 % inliers needs about 17 samples; the count adapts to it.
    EXPECT_LE(r.iterations, 60);
    // A plain least-squares fit on all points (what aligning.py's RANSAC degenerates to) is
    // far off: the outliers pull it.
    SimilarityTransform all;
    ASSERT_TRUE(fit_similarity(c.src, c.dst, {}, &all));
    EXPECT_GT(std::abs(all.s - kTruth.s) / kTruth.s, 0.1);
}

TEST(RansacSimilarity, NoisyInliersGiveAnUnbiasedFit) {
    Correspondences c = make(5000, 0.3, 3);
    std::mt19937 gen(9);
    std::normal_distribution<double> noise(0.0, 0.5);  // mm, on the camera points
    for (Vec3& p : c.dst) p += Vec3(noise(gen), noise(gen), noise(gen));
    Rng rng(78);
    const RansacResult r = ransac_similarity(c.src, c.dst, RansacOptions{}, rng);
    ASSERT_TRUE(r.ok());
    EXPECT_LT(rotation_error_deg(r.dst_from_src.R, kTruth.R), 0.1);
    EXPECT_LT((r.dst_from_src.t - kTruth.t).norm(), 0.1);
    EXPECT_NEAR(r.dst_from_src.s, kTruth.s, 0.001 * kTruth.s);
}

TEST(RansacSimilarity, SameKeySameResultOtherKeyOtherSamples) {
    const Correspondences c = make(1000, 0.5, 4);
    Rng a(5), b(5), other(6);
    const RansacResult ra = ransac_similarity(c.src, c.dst, RansacOptions{}, a);
    const RansacResult rb = ransac_similarity(c.src, c.dst, RansacOptions{}, b);
    const RansacResult ro = ransac_similarity(c.src, c.dst, RansacOptions{}, other);
    EXPECT_EQ(ra.iterations, rb.iterations);
    EXPECT_EQ(ra.inliers, rb.inliers);
    EXPECT_EQ(ra.dst_from_src.t, rb.dst_from_src.t);
    EXPECT_EQ(ra.inliers, ro.inliers);  // both find the truth
}

TEST(RansacSimilarity, AllOutliersFindsNoModelWithinItsBudget) {
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Vec3> src, dst;
    for (int i = 0; i < 300; ++i) {
        src.emplace_back(u(gen), u(gen), u(gen));
        dst.emplace_back(1000 * u(gen), 1000 * u(gen), 1000 * u(gen));
    }
    RansacOptions options;
    options.inlier_threshold = 1e-4;
    options.max_iterations = 200;
    Rng rng(1);
    const RansacResult r = ransac_similarity(src, dst, options, rng);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.iterations, 200);
    EXPECT_EQ(r.status, FitStatus::NoConsensus);
    EXPECT_EQ(r.detail, "RANSAC found no model with 3 inliers in 200 samples");
}

TEST(RansacIterationsNeeded, MatchesTheTextbookFormula) {
    // log(1 − 0.99) / log(1 − 0.5³) = 34.5 → 35.
    EXPECT_EQ(ransac_iterations_needed(0.5, 3, 0.99, 1000), 35);
    EXPECT_EQ(ransac_iterations_needed(1.0, 3, 0.99, 1000), 1);
    EXPECT_EQ(ransac_iterations_needed(0.0, 3, 0.99, 1000), 1000);
    EXPECT_EQ(ransac_iterations_needed(0.05, 3, 0.999, 1000), 1000);  // capped
}

TEST(FitNocs, PosesAnObjectFromItsNocsAndGivesItsSize) {
    // Points of a 100 × 60 × 40 mm box's surface; NOCS = p_model / diagonal + 0.5.
    const Vec3 size(100, 60, 40);
    const RigidTransform cam_from_model{axis_angle(Vec3(0.3, 1, 0.2), 0.7), Vec3(-20, 10, 700)};
    std::vector<Vec3> nocs, cam;
    for (int face = 0; face < 6; ++face)
        for (int i = 0; i <= 10; ++i)
            for (int j = 0; j <= 10; ++j) {
                Vec3 f(i / 10.0 - 0.5, j / 10.0 - 0.5, 0);
                Vec3 p;
                p[face / 2] = face % 2 ? 0.5 : -0.5;
                p[(face / 2 + 1) % 3] = f[0];
                p[(face / 2 + 2) % 3] = f[1];
                p = p.cwiseProduct(size);
                nocs.push_back(p / size.norm() + Vec3::Constant(0.5));
                cam.push_back(cam_from_model * p);
            }
    const InstanceFit fit = fit_nocs(nocs, cam, RansacOptions{}, 42);
    ASSERT_TRUE(fit.ok()) << fit.detail;
    EXPECT_LT(rotation_error_deg(fit.pose.R, cam_from_model.R), 1e-7);
    EXPECT_LT((fit.pose.t - cam_from_model.t).norm(), 1e-7);
    EXPECT_LT((fit.pose.size - size).norm(), 1e-7);
    EXPECT_NEAR(fit.nocs_scale_mm, size.norm(), 1e-7);
    EXPECT_EQ(fit.score, 1.0);
}

TEST(FitNocs, DegenerateInputsGiveAReasonNotAPose) {
    const std::vector<Vec3> two = {Vec3(0.1, 0.2, 0.3), Vec3(0.4, 0.5, 0.6)};
    const InstanceFit few = fit_nocs(two, two, RansacOptions{}, 1);
    EXPECT_FALSE(few.ok());
    EXPECT_EQ(few.status, FitStatus::TooFewPoints);
    EXPECT_EQ(few.detail, "fewer than 3 points with depth and NOCS (2)");
    EXPECT_EQ(few.points, 2);

    std::vector<Vec3> line_nocs, line_cam, good_nocs;
    for (int i = 0; i < 20; ++i) {
        line_nocs.emplace_back(0.1 + 0.01 * i, 0.5, 0.5);
        line_cam.emplace_back(i, 2.0 * i, 500 + 3.0 * i);
        good_nocs.emplace_back(0.1 + 0.01 * i, 0.3 + 0.02 * (i % 5), 0.5 + 0.01 * (i % 3));
    }
    const InstanceFit line = fit_nocs(good_nocs, line_cam, RansacOptions{}, 1);
    EXPECT_EQ(line.status, FitStatus::DegeneratePoints);
    EXPECT_EQ(line.detail, "all points are collinear");
    std::vector<Vec3> spread_cam;
    for (const Vec3& n : good_nocs) spread_cam.push_back(100 * n + Vec3(0, 0, 500));
    const InstanceFit flat = fit_nocs(line_nocs, spread_cam, RansacOptions{}, 1);
    EXPECT_EQ(flat.status, FitStatus::DegeneratePoints);
    EXPECT_EQ(flat.detail, "all NOCS values are collinear");
}

}  // namespace
}  // namespace ov9d

namespace ov9d {
namespace {

// ov9d's allocation-free Umeyama against Eigen's own on noisy, non-exact data.
TEST(FitSimilarity, AgreesWithEigenUmeyamaOnNoisyData) {
    std::mt19937 gen(21);
    std::normal_distribution<double> g(0, 1);
    std::vector<Vec3> src, dst;
    Eigen::Matrix3Xd S(3, 500), D(3, 500);
    for (int i = 0; i < 500; ++i) {
        src.emplace_back(g(gen), 0.5 * g(gen), 0.2 * g(gen));
        dst.push_back(kTruth * src.back() + Vec3(g(gen), g(gen), g(gen)) * 20);
        S.col(i) = src.back();
        D.col(i) = dst.back();
    }
    SimilarityTransform m;
    ASSERT_TRUE(fit_similarity(src, dst, {}, &m));
    const Mat4 eigen = Eigen::umeyama(S, D, true);
    EXPECT_NEAR((m.s * m.R - eigen.topLeftCorner<3, 3>()).norm(), 0, 1e-9 * m.s);
    EXPECT_NEAR((m.t - eigen.topRightCorner<3, 1>()).norm(), 0, 1e-9);
}

}  // namespace
}  // namespace ov9d
