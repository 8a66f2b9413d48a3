// The PCA baseline: a pose from the observed points alone, with no model and no NOCS. The
// model axes are the points' principal axes, longest first (x, y, z), so it sees a frame that
// is consistent for one object shape, not the category's canonical one.
#pragma once

#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/io/instance_fit.h"

namespace ov9d {

struct PcaOptions {
    // Extents are taken between the percentile p and 100 − p of the points' coordinates along
    // each axis (linear interpolation, numpy's default), so a few stray depth pixels do not
    // inflate the box. 0 = min and max.
    double percentile = 1.0;
};

// R = [e0 e1 e2] (columns; eigenvectors of the points' covariance by decreasing eigenvalue).
// Sign rule: e0 and e1 point to where the points' third central moment along them is positive
// (the long tail); when it is zero within 1e-9 σ³ (a symmetric spread) they point toward the
// camera (e · mean ≤ 0) and, failing that, their largest component is positive. e2 = e0 × e1.
// t = the centre of the percentile box along those axes; size = its extents.
// Fails on fewer than 3 points (TooFewPoints), non-finite or collinear points
// (DegeneratePoints).
InstanceFit fit_pca(const std::vector<Vec3>& points_cam_mm, const PcaOptions& options = {});

// numpy.percentile(values, q) with linear interpolation; values is reordered. q in [0, 100].
double percentile_linear(std::vector<double>& values, double q);

}  // namespace ov9d
