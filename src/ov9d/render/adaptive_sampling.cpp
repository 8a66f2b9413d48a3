#include "ov9d/render/adaptive_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ov9d {

int AdaptiveSampling::pass_end(int taken, int max_spp) const {
    if (!enabled()) return max_spp;
    return std::min(taken == 0 ? min_spp : 2 * taken, max_spp);
}

Eigen::Array3d PixelMoments::variance() const {
    return ((sum_sq_ - sum_ * mean()) / (count_ - 1.0)).max(0.0);
}

double PixelMoments::relative_error() const {
    if (count_ < 2) return std::numeric_limits<double>::infinity();
    const double standard_error = (variance() / double(count_)).sqrt().sum();
    // Cycles' epsilon: black pixels with any noise do not converge at once.
    return standard_error / (1e-4 + std::sqrt(std::max(0.0, mean().sum())));
}

double PixelMoments::levels_per_sample() const {
    if (count_ < 2) return std::numeric_limits<double>::infinity();
    const Eigen::Array3d m = mean(), var = variance();
    double sigma2 = 0;
    for (int c = 0; c < 3; ++c) {
        if (!(var[c] > 0)) continue;
        // Written values clip at white, where the error of a mean surely above it is 0: the
        // slope counts by the chance that the mean (normal, of its standard error) lies below
        // white, so a mean that one bright sample lifted past white still counts.
        const double standard_error = std::sqrt(var[c] / count_);
        const double below_white = 0.5 * std::erfc((m[c] - 1.0) / (M_SQRT2 * standard_error));
        const double slope = 255.0 * srgb_encode_slope(std::clamp(m[c], 0.0, 1.0)) * below_white;
        sigma2 += slope * slope * var[c];
    }
    return std::sqrt(sigma2) / count_;
}

}  // namespace ov9d
