#include "ov9d/estimate/point_spread.h"

#include <Eigen/Eigenvalues>

namespace ov9d {

PointSpread point_spread(const std::vector<Vec3>& points) {
    PointSpread s;
    if (points.empty()) return s;
    for (const Vec3& p : points) s.mean += p;
    s.mean /= double(points.size());
    if (!s.mean.allFinite()) {
        s.finite = false;
        return s;
    }
    Mat3 cov = Mat3::Zero();
    for (const Vec3& p : points) {
        const Vec3 d = p - s.mean;
        cov.noalias() += d * d.transpose();
    }
    cov /= double(points.size());
    Eigen::SelfAdjointEigenSolver<Mat3> solver(cov);
    s.eigenvalues = solver.eigenvalues();
    s.eigenvectors = solver.eigenvectors();
    return s;
}

}  // namespace ov9d
