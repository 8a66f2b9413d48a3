// Distribution1D's guide table finds the same cell as a binary search over the cumulative
// weights, for every u, whatever the weights' shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ov9d/render/distribution.h"

namespace ov9d {
namespace {

// The cell a plain binary search picks (the last whose cumulative weight is <= u · total),
// moved off zero-weight cells as sample_discrete does.
int searched_cell(const std::vector<double>& weights, double u) {
    std::vector<double> cdf(weights.size() + 1, 0.0);
    for (size_t i = 0; i < weights.size(); ++i) cdf[i + 1] = cdf[i] + weights[i];
    const int n = int(weights.size());
    int cell = int(std::upper_bound(cdf.begin(), cdf.end(), u * cdf.back()) - cdf.begin()) - 1;
    cell = std::clamp(cell, 0, n - 1);
    while (cell > 0 && weights[size_t(cell)] == 0) --cell;
    while (cell < n - 1 && weights[size_t(cell)] == 0) ++cell;
    return cell;
}

std::vector<std::vector<double>> shapes() {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<std::vector<double>> out;
    out.push_back(std::vector<double>(64, 1.0));  // uniform
    std::vector<double> peaked(1024, 1e-6);       // one cell holds nearly everything
    peaked[700] = 1.0;
    out.push_back(peaked);
    std::vector<double> gaps(300);  // zero cells between random ones
    for (size_t i = 0; i < gaps.size(); ++i) gaps[i] = i % 3 == 0 ? unit(rng) : 0.0;
    out.push_back(gaps);
    std::vector<double> window(1024);  // the pixel filter's: tiny tails, a broad middle
    for (size_t i = 0; i < window.size(); ++i) {
        const double a = 2 * M_PI * (double(i) + 0.5) / double(window.size());
        window[i] =
            0.35875 - 0.48829 * std::cos(a) + 0.14128 * std::cos(2 * a) - 0.01168 * std::cos(3 * a);
    }
    out.push_back(window);
    std::vector<double> heavy(4096);  // heavy-tailed random weights
    for (double& w : heavy) w = std::pow(unit(rng), 8.0);
    out.push_back(heavy);
    return out;
}

TEST(Distribution1D, TheGuideTablePicksTheCellABinarySearchPicks) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const std::vector<double>& weights : shapes()) {
        const Distribution1D d(weights);
        const int n = int(weights.size());
        std::vector<double> us;
        for (int i = 0; i < 20000; ++i) us.push_back(unit(rng));
        for (int j = 0; j <= n; ++j) {  // bucket edges and their neighbours
            const double edge = double(j) / n;
            us.push_back(edge);
            us.push_back(std::nextafter(edge, 0.0));
            if (j < n) us.push_back(std::nextafter(edge, 1.0));
        }
        for (const double u : us) {
            if (!(u < 1.0)) continue;
            ASSERT_EQ(d.sample_discrete(u), searched_cell(weights, u)) << "n " << n << " u " << u;
        }
    }
}

TEST(Distribution1D, ANonFiniteDrawStillLandsOnACellWithWeight) {
    const std::vector<double> weights = {0.0, 2.0, 0.0, 1.0};
    const Distribution1D d(weights);
    for (const double u : {std::nan(""), -1.0, 1.0, 5.0}) {
        const int cell = d.sample_discrete(u);
        ASSERT_GE(cell, 0);
        ASSERT_LT(cell, 4);
        EXPECT_GT(weights[size_t(cell)], 0.0) << u;
    }
}

}  // namespace
}  // namespace ov9d
