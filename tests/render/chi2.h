// Pearson's χ² goodness-of-fit test for sampling routines: a histogram of samples against the
// counts their claimed density predicts. Cells expected to hold few samples are pooled (the χ²
// approximation needs about five per cell), and a sample in a cell of density zero fails at
// once. The significance level is per family of tests, split Šidák-style over its members.
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace ov9d::test {

// Q(a, x) = Γ(a, x) / Γ(a), the regularised upper incomplete gamma function: a series below
// a + 1, a continued fraction (modified Lentz) above.
inline double gamma_q(double a, double x) {
    if (x <= 0) return 1.0;
    const double log_front = a * std::log(x) - x - std::lgamma(a);
    if (x < a + 1) {
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 1000 && std::abs(term) > 1e-16 * std::abs(sum); ++n) {
            term *= x / (a + n);
            sum += term;
        }
        return 1.0 - sum * std::exp(log_front);
    }
    const double tiny = 1e-300;
    double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
    for (int i = 1; i < 1000; ++i) {
        const double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1 / d;
        const double step = d * c;
        h *= step;
        if (std::abs(step - 1) < 1e-16) break;
    }
    return std::exp(log_front) * h;
}

// P(χ²_dof ≥ x).
inline double chi2_survival(double x, int dof) {
    return gamma_q(0.5 * dof, 0.5 * x);
}

struct Chi2Result {
    bool pass = false;
    double statistic = 0, p_value = 0;
    int dof = 0;
    std::string message;
};

// `observed` and `expected` counts per cell; passes if the p-value is at least the per-test
// level 1 − (1 − significance)^(1 / tests).
inline Chi2Result chi2_test(const std::vector<double>& observed,
                            const std::vector<double>& expected, double significance, int tests,
                            double min_expected = 5) {
    Chi2Result r;
    std::vector<size_t> order(expected.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return expected[a] < expected[b]; });
    double pooled_obs = 0, pooled_exp = 0;
    int pooled_cells = 0, cells = 0;
    for (size_t i : order) {
        if (expected[i] == 0) {
            if (observed[i] > 0) {
                std::ostringstream m;
                m << observed[i] << " samples in cell " << i << " of density zero";
                r.message = m.str();
                return r;
            }
        } else if (expected[i] < min_expected) {
            pooled_obs += observed[i];
            pooled_exp += expected[i];
            ++pooled_cells;
        } else if (pooled_cells > 0 && pooled_exp < min_expected) {
            // The pool is still too small: merge this cell into it.
            pooled_obs += observed[i];
            pooled_exp += expected[i];
            ++pooled_cells;
        } else {
            r.statistic += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
            ++cells;
        }
    }
    if (pooled_cells > 0) {
        r.statistic += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
        ++cells;
    }
    r.dof = cells - 1;
    r.p_value = r.dof > 0 ? chi2_survival(r.statistic, r.dof) : 1.0;
    const double level = 1.0 - std::pow(1.0 - significance, 1.0 / tests);
    r.pass = r.p_value >= level;
    std::ostringstream m;
    m << "chi2 = " << r.statistic << ", dof = " << r.dof << ", p = " << r.p_value << " (level "
      << level << ")";
    r.message = m.str();
    return r;
}

// ∫ f over [a, b] by adaptive Simpson, to `eps` or `depth` halvings.
template <class F>
double adaptive_simpson(const F& f, double a, double b, double eps, int depth) {
    struct Step {
        const F& f;
        double run(double a, double fa, double m, double fm, double b, double fb, double whole,
                   double eps, int depth) const {
            const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
            const double flm = f(lm), frm = f(rm);
            const double left = (m - a) / 6 * (fa + 4 * flm + fm);
            const double right = (b - m) / 6 * (fm + 4 * frm + fb);
            const double delta = left + right - whole;
            if (depth <= 0 || std::abs(delta) <= 15 * eps) return left + right + delta / 15;
            return run(a, fa, lm, flm, m, fm, left, 0.5 * eps, depth - 1) +
                   run(m, fm, rm, frm, b, fb, right, 0.5 * eps, depth - 1);
        }
    };
    const double m = 0.5 * (a + b), fa = f(a), fm = f(m), fb = f(b);
    return Step{f}.run(a, fa, m, fm, b, fb, (b - a) / 6 * (fa + 4 * fm + fb), eps, depth);
}

// ∫∫ f(x, y) over [x0, x1] × [y0, y1], nested adaptive Simpson.
template <class F>
double adaptive_simpson_2d(const F& f, double x0, double y0, double x1, double y1, double eps,
                           int depth) {
    auto inner = [&](double y) {
        return adaptive_simpson([&](double x) { return f(x, y); }, x0, x1, eps, depth);
    };
    return adaptive_simpson(inner, y0, y1, eps, depth);
}

}  // namespace ov9d::test
