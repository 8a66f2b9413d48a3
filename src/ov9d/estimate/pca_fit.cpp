#include "ov9d/estimate/pca_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "ov9d/estimate/point_spread.h"

namespace ov9d {

double percentile_linear(std::vector<double>& values, double q) {
    const double pos = q / 100.0 * double(values.size() - 1);
    const std::size_t lo = std::size_t(std::floor(pos));
    std::nth_element(values.begin(), values.begin() + lo, values.end());
    const double a = values[lo];
    if (lo + 1 >= values.size()) return a;
    const double b = *std::min_element(values.begin() + lo + 1, values.end());
    return a + (pos - double(lo)) * (b - a);
}

namespace {

// The sign that makes `axis` follow the rule in pca_fit.h.
double axis_sign(const std::vector<Vec3>& points, const Vec3& mean, const Vec3& axis,
                 double variance) {
    double m3 = 0;
    for (const Vec3& p : points) {
        const double d = axis.dot(p - mean);
        m3 += d * d * d;
    }
    m3 /= double(points.size());
    const double sigma3 = std::pow(std::max(variance, 0.0), 1.5);
    if (std::abs(m3) > 1e-9 * sigma3) return m3 > 0 ? 1.0 : -1.0;
    const double toward = axis.dot(mean);
    if (std::abs(toward) > 1e-12 * mean.norm()) return toward < 0 ? 1.0 : -1.0;
    Eigen::Index largest;
    axis.cwiseAbs().maxCoeff(&largest);
    return axis[largest] >= 0 ? 1.0 : -1.0;
}

}  // namespace

InstanceFit fit_pca(const std::vector<Vec3>& points, const PcaOptions& options) {
    const int n = int(points.size());
    if (n < 3)
        return InstanceFit::failure(FitStatus::TooFewPoints,
                                    "fewer than 3 points (" + std::to_string(n) + ")", n);
    const PointSpread spread = point_spread(points);
    if (!spread.finite)
        return InstanceFit::failure(FitStatus::DegeneratePoints, "non-finite points", n);
    if (spread.collinear())
        return InstanceFit::failure(FitStatus::DegeneratePoints, "all points are collinear", n);

    // Eigen sorts eigenvalues ascending.
    const Vec3 eigenvalues = spread.eigenvalues;
    Vec3 e0 = spread.eigenvectors.col(2), e1 = spread.eigenvectors.col(1);
    e0 *= axis_sign(points, spread.mean, e0, eigenvalues[2]);
    e1 *= axis_sign(points, spread.mean, e1, eigenvalues[1]);
    Mat3 R;
    R.col(0) = e0;
    R.col(1) = e1;
    R.col(2) = e0.cross(e1).normalized();

    Vec3 lo, hi;
    std::vector<double> along(points.size());
    for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < n; ++i) along[i] = R.col(k).dot(points[i] - spread.mean);
        lo[k] = percentile_linear(along, options.percentile);
        hi[k] = percentile_linear(along, 100.0 - options.percentile);
    }
    InstanceFit fit = InstanceFit::success();
    fit.pose.R = R;
    fit.pose.t = spread.mean + R * (0.5 * (lo + hi));
    fit.pose.size = hi - lo;
    fit.score = 1.0;
    fit.points = n;
    fit.inliers = n;
    return fit;
}

}  // namespace ov9d
