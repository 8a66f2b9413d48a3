#include "ov9d/render/distribution.h"

#include <algorithm>
#include <cmath>

namespace ov9d {

Distribution1D::Distribution1D(std::vector<double> weights) : weights_(std::move(weights)) {
    cdf_.assign(weights_.size() + 1, 0.0);
    for (size_t i = 0; i < weights_.size(); ++i) {
        double w = weights_[i];
        if (!(w > 0) || !std::isfinite(w)) w = weights_[i] = 0.0;
        cdf_[i + 1] = cdf_[i] + w;
    }
    total_ = cdf_.back();
    // guide_[j]: the cell upper_bound picks for the target at the start of bucket j, so a
    // target's cell is at most a few steps from its bucket's entry (the guide-table method).
    if (total_ > 0) {
        guide_.resize(weights_.size());
        for (size_t j = 0; j < guide_.size(); ++j)
            guide_[j] = cell_at(double(j) / double(guide_.size()) * total_, 0);
    }
}

int Distribution1D::cell_at(double target, int start) const {
    // The last i with cdf_[i] <= target (upper_bound's answer minus one), from any start: a
    // few steps from a bucket's entry, a binary search where many cells share a bucket.
    int i = start;
    while (i > 0 && cdf_[size_t(i)] > target) --i;  // a start past the target (rounding)
    for (int steps = 0; i + 1 < int(cdf_.size()) && cdf_[size_t(i) + 1] <= target; ++i) {
        if (++steps == 8) {
            return int(std::upper_bound(cdf_.begin() + i + 1, cdf_.end(), target) - cdf_.begin()) -
                   1;
        }
    }
    return i;
}

int Distribution1D::sample_discrete(double u, double* pmf_out, double* remapped) const {
    const int n = size();
    int cell;
    if (total_ > 0) {
        const double target = u * total_;
        const double u_bucket = u > 0 ? std::min(u, 1.0) : 0.0;  // NaN too
        const int bucket = std::min(int(u_bucket * double(n)), n - 1);
        cell = std::clamp(cell_at(target, guide_[size_t(bucket)]), 0, n - 1);
        while (cell > 0 && weights_[cell] == 0) --cell;  // never land on a zero cell
        while (cell < n - 1 && weights_[cell] == 0) ++cell;
    } else {
        cell = std::clamp(int(u * n), 0, n - 1);
    }
    if (pmf_out) *pmf_out = total_ > 0 ? weights_[cell] / total_ : 1.0 / n;
    if (remapped) {
        double r = total_ > 0 && weights_[cell] > 0 ? (u * total_ - cdf_[cell]) / weights_[cell]
                                                    : u * n - cell;
        *remapped = std::clamp(r, 0.0, 1.0 - 1e-12);
    }
    return cell;
}

double Distribution1D::sample_continuous(double u, double* pdf_out, int* cell_out) const {
    double pmf_cell, offset;
    const int cell = sample_discrete(u, &pmf_cell, &offset);
    const int n = size();
    if (pdf_out) *pdf_out = pmf_cell * n;
    if (cell_out) *cell_out = cell;
    return (cell + offset) / n;
}

double Distribution1D::pdf(double x) const {
    const int n = size();
    if (n == 0) return 0.0;
    const int cell = std::clamp(int(x * n), 0, n - 1);
    return (total_ > 0 ? weights_[cell] / total_ : 1.0 / n) * n;
}

Distribution2D::Distribution2D(const std::vector<double>& weights, int nx, int ny) {
    std::vector<double> row_totals(ny);
    rows_.reserve(ny);
    for (int y = 0; y < ny; ++y) {
        rows_.emplace_back(std::vector<double>(weights.begin() + size_t(y) * nx,
                                               weights.begin() + size_t(y + 1) * nx));
        row_totals[y] = rows_.back().total();
    }
    marginal_ = Distribution1D(std::move(row_totals));
}

Vec2 Distribution2D::sample(const Vec2& u, double* pdf_out) const {
    double pdf_y, pdf_x;
    int row;
    const double y = marginal_.sample_continuous(u.y(), &pdf_y, &row);
    const double x = rows_[row].sample_continuous(u.x(), &pdf_x);
    if (pdf_out) *pdf_out = pdf_x * pdf_y;
    return {x, y};
}

double Distribution2D::pdf(const Vec2& p) const {
    const int ny = int(rows_.size());
    const int row = std::clamp(int(p.y() * ny), 0, ny - 1);
    return marginal_.pdf(p.y()) * rows_[row].pdf(p.x());
}

}  // namespace ov9d
