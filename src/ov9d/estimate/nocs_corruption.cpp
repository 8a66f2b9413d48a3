#include "ov9d/estimate/nocs_corruption.h"

#include <cmath>
#include <numeric>

namespace ov9d {

void corrupt_nocs(std::vector<Vec3>* nocs01, double sigma, double outlier_fraction, Rng& rng) {
    std::vector<Vec3>& v = *nocs01;
    if (sigma > 0)
        for (Vec3& p : v)
            for (int c = 0; c < 3; ++c) p[c] += sigma * rng.normal();
    const std::size_t n = v.size();
    const std::size_t outliers = std::size_t(std::llround(outlier_fraction * double(n)));
    if (outliers == 0) return;
    // A partial Fisher–Yates shuffle picks the outliers.
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    for (std::size_t k = 0; k < outliers && k < n; ++k) {
        const std::size_t j = k + rng.below(std::uint32_t(n - k));
        std::swap(order[k], order[j]);
        // One draw a statement (arguments have no evaluation order): z, y, x as g++ drew them.
        const double z = rng.uniform(), y = rng.uniform(), x = rng.uniform();
        v[order[k]] = Vec3(x, y, z);
    }
}

}  // namespace ov9d
