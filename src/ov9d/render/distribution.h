// Piecewise-constant distributions for importance sampling (environment maps, light choice).
#pragma once

#include <vector>

#include "ov9d/core/transform.h"

namespace ov9d {

// Over [0, 1), n equal cells with the given non-negative weights.
class Distribution1D {
  public:
    Distribution1D() = default;
    explicit Distribution1D(std::vector<double> weights);

    int size() const { return int(weights_.size()); }
    double total() const { return total_; }
    // A cell with probability weight / total, and the continuous position inside it.
    // `remapped`, if given, receives u's position inside the chosen cell, uniform in [0, 1).
    int sample_discrete(double u, double* pmf = nullptr, double* remapped = nullptr) const;
    double sample_continuous(double u, double* pdf, int* cell = nullptr) const;
    double pmf(int cell) const { return total_ > 0 ? weights_[cell] / total_ : 0.0; }
    // Density of a continuous position (cells have width 1/n).
    double pdf(double x) const;

  private:
    int cell_at(double target, int start) const;

    std::vector<double> weights_;
    std::vector<double> cdf_;  // size n + 1
    std::vector<int> guide_;   // size n where total_ > 0: a start cell per bucket of u
    double total_ = 0.0;
};

// Over [0, 1)², rows of cells: the marginal over rows, then the row's conditional.
class Distribution2D {
  public:
    Distribution2D() = default;
    // weights[y * nx + x]
    Distribution2D(const std::vector<double>& weights, int nx, int ny);

    Vec2 sample(const Vec2& u, double* pdf) const;
    double pdf(const Vec2& p) const;
    bool empty() const { return rows_.empty(); }

  private:
    std::vector<Distribution1D> rows_;
    Distribution1D marginal_;
};

}  // namespace ov9d
