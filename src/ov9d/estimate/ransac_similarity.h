// A similarity transform dst = s·R·src + t from correspondences with outliers: Umeyama's
// closed form on minimal samples of 3, scored by MSAC (truncated squared residuals), with an
// adaptive iteration count, local optimisation of every new best model on its inliers, and a
// final refit on the inliers until they no longer change.
#pragma once

#include <string>
#include <vector>

#include "ov9d/core/rng.h"
#include "ov9d/core/transform.h"
#include "ov9d/io/instance_fit.h"

namespace ov9d {

struct RansacOptions {
    // Inlier threshold on ‖s·R·src + t − dst‖, relative to the extent of dst (the diagonal of
    // its bounding box): in mm when dst is in mm, whatever the object's size.
    double inlier_threshold = 0.05;
    double confidence = 0.999;  // of having drawn one all-inlier sample, for the adaptive count
    int max_iterations = 1000;
    int local_optimisation_steps = 4;  // refits of each new best model on its inliers
    int refit_rounds = 10;             // final refits while the inlier set changes
};

struct RansacResult {
    FitStatus status = FitStatus::Other;  // Ok, TooFewPoints, DegeneratePoints or NoConsensus
    std::string detail;                   // why not, for a person
    SimilarityTransform dst_from_src;
    std::vector<int> inliers;  // indices, ascending
    int iterations = 0;        // samples drawn
    double threshold = 0.0;    // the absolute inlier threshold used (dst units)

    bool ok() const { return status == FitStatus::Ok; }
};

// src and dst have the same size. Draws samples from `rng` only, so equal inputs and keys give
// equal results on any thread.
RansacResult ransac_similarity(const std::vector<Vec3>& src, const std::vector<Vec3>& dst,
                               const RansacOptions& options, Rng& rng);

// Umeyama's least-squares similarity on the listed correspondences (all when `subset` is
// empty); nullopt-like failure as ok = false when it is degenerate (zero spread, non-finite).
bool fit_similarity(const std::vector<Vec3>& src, const std::vector<Vec3>& dst,
                    const std::vector<int>& subset, SimilarityTransform* out);

// The iteration count that draws an all-inlier sample of `sample_size` with `confidence`
// when a fraction `inlier_ratio` are inliers, at most `max_iterations`.
int ransac_iterations_needed(double inlier_ratio, int sample_size, double confidence,
                             int max_iterations);

}  // namespace ov9d
