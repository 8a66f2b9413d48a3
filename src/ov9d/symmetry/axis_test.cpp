#include "ov9d/symmetry/axis_test.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ov9d {

const std::vector<double>& continuous_test_angles() {
    static const std::vector<double> angles = [] {
        std::vector<double> a;
        const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
        for (int k = 1; k <= 12; ++k) a.push_back(2 * M_PI * std::fmod(k * golden, 1.0));
        return a;
    }();
    return angles;
}

RotationScore axis_score(const SymmetryScorer& scorer, const Vec3& axis, int order,
                         ScoreLevel level) {
    if (order > 0) return scorer.score(axis_angle(axis, 2 * M_PI / order), level);
    RotationScore worst;
    for (double angle : continuous_test_angles()) {
        const RotationScore s = scorer.score(axis_angle(axis, angle), level);
        worst.shape = std::max(worst.shape, s.shape);
        worst.far = std::max(worst.far, s.far);
        worst.color = std::max(worst.color, s.color);
    }
    return worst;
}

bool holds_at(const RotationScore& score, double shape) {
    // A far fraction of 1% per 0.1% of mean distance allowed: noise spreads the distances
    // evenly, a part that does not map puts them all far.
    return score.shape <= shape && score.far <= 10 * shape;
}

Vec3 refine_axis(const SymmetryScorer& scorer, const Vec3& axis, int order, double step_rad,
                 int* rotations_scored) {
    // Few queries while the steps are large, all of them for the last tenths of a degree (the
    // sampling noise of a few hundred points moves the minimum by about that much).
    const double fine_step = 0.1 * M_PI / 180, min_step = 0.005 * M_PI / 180;
    auto cost = [&](const Vec3& a, double step) {
        const ScoreLevel level = step > fine_step ? ScoreLevel::Screen : ScoreLevel::Full;
        // Continuous: a few angles stand in for all of them while searching.
        *rotations_scored += order > 0 ? 1 : 3;
        if (order > 0) return scorer.score(axis_angle(a, 2 * M_PI / order), level).shape;
        double sum = 0;
        for (int k = 0; k < 3; ++k)
            sum += scorer.score(axis_angle(a, continuous_test_angles()[k]), level).shape;
        return sum;
    };
    Vec3 best = axis.normalized();
    double best_cost = cost(best, step_rad);
    bool fine = step_rad <= fine_step;
    for (double step = step_rad; step >= min_step;) {
        if (!fine && step <= fine_step) {
            fine = true;
            best_cost = cost(best, step);  // the same point at the finer level
        }
        const Vec3 helper = std::abs(best.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
        const Vec3 u = best.cross(helper).normalized();
        const Vec3 v = best.cross(u);
        bool moved = false;
        for (const Vec3& direction : {u, Vec3(-u), v, Vec3(-v)}) {
            const Vec3 trial = (best + std::tan(step) * direction).normalized();
            const double c = cost(trial, step);
            if (c < best_cost) {
                best_cost = c;
                best = trial;
                moved = true;
                break;
            }
        }
        if (!moved) step *= 0.5;
    }
    return best;
}

AxisVerdict test_axis(const SymmetryScorer& scorer, const Vec3& axis,
                      const ProposalSettings& settings, int* rotations_scored) {
    AxisVerdict verdict;
    verdict.finding.axis = axis.normalized();
    // Screened first, at every order; only those that came near are scored in full.
    const double near = 2 * settings.approximate_shape;
    std::vector<RotationScore> by_order(settings.max_order + 1);
    double best_discrete = 1;
    for (int n = 2; n <= settings.max_order; ++n) {
        by_order[n] = axis_score(scorer, axis, n, ScoreLevel::Screen);
        if (by_order[n].shape <= near) by_order[n] = axis_score(scorer, axis, n);
        best_discrete = std::min(best_discrete, by_order[n].shape);
    }
    RotationScore continuous = axis_score(scorer, axis, 0, ScoreLevel::Screen);
    if (continuous.shape <= near) continuous = axis_score(scorer, axis, 0);
    *rotations_scored +=
        2 * (settings.max_order - 1 + static_cast<int>(continuous_test_angles().size()));
    verdict.best = continuous;
    for (int n = 2; n <= settings.max_order; ++n)
        if (by_order[n].shape < verdict.best.shape) verdict.best = by_order[n];

    auto choose = [&](int order, const RotationScore& score, bool approximate) {
        verdict.holds = true;
        verdict.finding.order = order;
        verdict.finding.score = score;
        verdict.finding.approximate = approximate;
        verdict.finding.texture_breaks =
            scorer.textured() && score.color > settings.texture_breaks_color;
    };
    // An order holds when every rotation by 2πk/n does, not only k = 1: a noisy 8-fold prism
    // passes loosely at 36° (near 45°), but not at 72°. Scores by reduced fraction k/n.
    auto rotation_holds = [&](int k, int n, double threshold) {
        const int g = std::gcd(k, n);
        if (k / g == 1) return holds_at(by_order[n / g], threshold);
        ++*rotations_scored;
        return holds_at(scorer.score(axis_angle(axis, 2 * M_PI * k / n)), threshold);
    };
    auto largest_order = [&](double threshold) {
        for (int n = settings.max_order; n >= 2; --n) {
            bool holds = holds_at(by_order[n], threshold);
            for (int k = 2; holds && k <= n / 2; ++k) holds = rotation_holds(k, n, threshold);
            if (holds) return n;
        }
        return 0;
    };
    // Continuous when it holds about as well as the best order: a scanned can is "exactly"
    // 12-fold at 30° by chance and loosely continuous, while a noisy 8-fold prism is loosely
    // continuous too but clearly better at 45°.
    if (holds_at(continuous, settings.approximate_shape) &&
        continuous.shape <= 2 * best_discrete + settings.exact_shape) {
        choose(0, continuous, !holds_at(continuous, settings.exact_shape));
    } else if (int n = largest_order(settings.exact_shape)) {
        choose(n, by_order[n], false);
    } else if (int m = largest_order(settings.approximate_shape)) {
        choose(m, by_order[m], true);
    }
    return verdict;
}

}  // namespace ov9d
