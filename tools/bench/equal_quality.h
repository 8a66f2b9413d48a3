// Equal-quality comparison: a renderer's (time, error) points from a sweep of sample counts,
// and the time it needs to reach a given error, interpolated log-log (error ∝ time^−½ for an
// unbiased Monte Carlo renderer, a straight line on log-log axes).
#pragma once

#include <vector>

namespace ov9d::bench {

struct SweepPoint {
    int spp = 0;
    double seconds = 0;
    double rmse = 0;
};

// Time to reach `target_rmse`, from the first pair of neighbouring points (by spp) whose errors
// bracket it; NaN if no pair does (the target is outside the sweep: no extrapolation).
double seconds_to_reach(const std::vector<SweepPoint>& sweep, double target_rmse);

// The sample counts to sweep one renderer over so that it brackets the other's errors at
// `spp`: half the smallest below (a renderer less noisy per sample), twice and four times the
// largest above (one noisier).
std::vector<int> bracketing_sweep(const std::vector<int>& spp);

}  // namespace ov9d::bench
