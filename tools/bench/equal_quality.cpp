#include "equal_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ov9d::bench {

double seconds_to_reach(const std::vector<SweepPoint>& sweep, double target_rmse) {
    std::vector<SweepPoint> s = sweep;
    std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.spp < b.spp; });
    const double log_target = std::log(target_rmse);
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        const double e0 = s[i].rmse, e1 = s[i + 1].rmse;
        if (!(e0 >= target_rmse && target_rmse >= e1) || !(e0 > e1) || !(e1 > 0)) continue;
        const double f = (log_target - std::log(e0)) / (std::log(e1) - std::log(e0));
        return std::exp(std::log(s[i].seconds) +
                        f * (std::log(s[i + 1].seconds) - std::log(s[i].seconds)));
    }
    // Exactly on a point (e.g. the last one), which no bracket with e0 > e1 caught.
    for (const SweepPoint& p : s)
        if (p.rmse == target_rmse) return p.seconds;
    return std::numeric_limits<double>::quiet_NaN();
}

std::vector<int> bracketing_sweep(const std::vector<int>& spp) {
    std::vector<int> sweep = spp;
    if (sweep.empty()) return sweep;
    if (sweep.front() >= 2) sweep.insert(sweep.begin(), sweep.front() / 2);
    sweep.push_back(2 * spp.back());
    sweep.push_back(4 * spp.back());
    return sweep;
}

}  // namespace ov9d::bench
