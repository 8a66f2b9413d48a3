#include "ov9d/render/adaptive_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ov9d {

int AdaptiveSampling::pass_end(int taken, int max_spp) const {
    if (!enabled()) return max_spp;
    return std::min(taken == 0 ? min_spp : 2 * taken, max_spp);
}

double PixelMoments::relative_error() const {
    if (count_ < 2) return std::numeric_limits<double>::infinity();
    const double n = count_;
    const Eigen::Array3d mean = sum_ / n;
    // The unbiased sample variance, floored at 0 where rounding leaves a tiny negative.
    const Eigen::Array3d variance = ((sum_sq_ - sum_ * mean) / (n - 1)).max(0.0);
    const double standard_error = (variance / n).sqrt().sum();
    // Cycles' epsilon: black pixels with any noise do not converge at once.
    return standard_error / (1e-4 + std::sqrt(std::max(0.0, mean.sum())));
}

}  // namespace ov9d
