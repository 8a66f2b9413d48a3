// Mean and covariance of a point set, for the degeneracy tests both estimators need.
#pragma once

#include <vector>

#include "ov9d/core/transform.h"

namespace ov9d {

struct PointSpread {
    bool finite = true;
    Vec3 mean = Vec3::Zero();
    Vec3 eigenvalues = Vec3::Zero();       // of the covariance, ascending
    Mat3 eigenvectors = Mat3::Identity();  // columns, matching eigenvalues

    // The points lie on a line (or a point): the second-largest spread is below 1e-12 of the
    // largest (relative, so the test holds in mm as in NOCS units).
    bool collinear() const { return !(eigenvalues[1] > 1e-12 * eigenvalues[2]); }
};

PointSpread point_spread(const std::vector<Vec3>& points);

}  // namespace ov9d
