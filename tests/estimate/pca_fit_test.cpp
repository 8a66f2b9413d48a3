// The PCA baseline: exact on an elongated box's whole surface (up to the box's symmetries, by
// its documented sign rule), percentiles as numpy computes them, and its degenerate inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "ov9d/estimate/pca_fit.h"

namespace ov9d {
namespace {

// A box's six faces sampled on a regular grid: its covariance is diagonal in the box frame,
// with distinct eigenvalues when the extents differ.
std::vector<Vec3> box_surface(const Vec3& size, const RigidTransform& cam_from_model, int n = 20) {
    std::vector<Vec3> points;
    for (int face = 0; face < 6; ++face)
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                Vec3 p;
                p[face / 2] = face % 2 ? 0.5 : -0.5;
                p[(face / 2 + 1) % 3] = double(i) / n - 0.5;
                p[(face / 2 + 2) % 3] = double(j) / n - 0.5;
                points.push_back(cam_from_model * p.cwiseProduct(size));
            }
    return points;
}

TEST(FitPca, ElongatedBoxExactlyUpToItsSymmetry) {
    const Vec3 size(200, 80, 30);  // longest first: the PCA's axis order is the model's
    const RigidTransform cam_from_model{axis_angle(Vec3(1, 2, 3), 1.1), Vec3(50, -30, 800)};
    PcaOptions options;
    options.percentile = 0;
    const InstanceFit fit = fit_pca(box_surface(size, cam_from_model), options);
    ASSERT_TRUE(fit.ok()) << fit.detail;
    EXPECT_LT((fit.pose.t - cam_from_model.t).norm(), 1e-9);
    EXPECT_LT((fit.pose.size - size).norm(), 1e-9);
    // R equals the truth up to the box's symmetries: diag(±1, ±1, ±1) with det +1.
    const Mat3 D = cam_from_model.R.transpose() * fit.pose.R;
    EXPECT_NEAR(D.determinant(), 1.0, 1e-12);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(std::abs(D(r, c)), r == c ? 1.0 : 0.0, 1e-9);
    // The symmetric spread falls back to "toward the camera": x and y point at it.
    EXPECT_LT(fit.pose.R.col(0).dot(fit.pose.t), 0);
    EXPECT_LT(fit.pose.R.col(1).dot(fit.pose.t), 0);
}

TEST(FitPca, ALongTailFixesTheAxisSign) {
    // Points spread along camera x with a long tail toward +x: x follows the tail.
    std::vector<Vec3> points;
    for (int i = 0; i < 100; ++i)
        points.emplace_back(i < 90 ? i * 0.1 : 9 + (i - 90) * 5.0, 0, 500);
    for (int i = 0; i < 20; ++i) points.emplace_back(10, 0.1 * i, 500 + 0.05 * i);
    const InstanceFit fit = fit_pca(points, PcaOptions{0});
    ASSERT_TRUE(fit.ok());
    EXPECT_GT(fit.pose.R(0, 0), 0.99);
    EXPECT_NEAR(fit.pose.R.determinant(), 1.0, 1e-12);
}

TEST(FitPca, PercentilesIgnoreStrayPoints) {
    const Vec3 size(200, 80, 30);
    std::vector<Vec3> points = box_surface(size, RigidTransform{});
    const std::size_t n = points.size();
    points.emplace_back(900, 0, 0);  // one stray depth pixel far along x
    PcaOptions options;
    options.percentile = 1;
    const InstanceFit fit = fit_pca(points, options);
    ASSERT_TRUE(fit.ok());
    EXPECT_NEAR(fit.pose.size[0], 200, 5) << n;
}

TEST(PercentileLinear, AgreesWithNumpy) {
    // numpy.percentile([1, 2, 3, 4, 10], q) for q = 0, 25, 50, 90, 100: 1, 2, 3, 7.6, 10.
    std::vector<double> v = {10, 3, 1, 4, 2};
    EXPECT_DOUBLE_EQ(percentile_linear(v, 0), 1);
    EXPECT_DOUBLE_EQ(percentile_linear(v, 25), 2);
    EXPECT_DOUBLE_EQ(percentile_linear(v, 50), 3);
    EXPECT_NEAR(percentile_linear(v, 90), 7.6, 1e-12);
    EXPECT_DOUBLE_EQ(percentile_linear(v, 100), 10);
}

TEST(FitPca, DegenerateInputsGiveAReason) {
    auto expect_failure = [](const InstanceFit& fit, FitStatus status, const char* detail) {
        EXPECT_FALSE(fit.ok());
        EXPECT_EQ(fit.status, status);
        EXPECT_EQ(fit.detail, detail);
    };
    expect_failure(fit_pca({}), FitStatus::TooFewPoints, "fewer than 3 points (0)");
    expect_failure(fit_pca({Vec3(1, 2, 3), Vec3(2, 3, 4)}), FitStatus::TooFewPoints,
                   "fewer than 3 points (2)");
    std::vector<Vec3> line;
    for (int i = 0; i < 10; ++i) line.emplace_back(i, 2 * i, 500);
    expect_failure(fit_pca(line), FitStatus::DegeneratePoints, "all points are collinear");
    std::vector<Vec3> nan = {Vec3(1, 2, 3), Vec3(2, 3, 4), Vec3(NAN, 0, 1)};
    expect_failure(fit_pca(nan), FitStatus::DegeneratePoints, "non-finite points");
}

}  // namespace
}  // namespace ov9d
