#include "ov9d/render/pixel_filter.h"

#include <cmath>
#include <vector>

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

// Cells of the tabulated window. Within a cell the table's density is constant where the
// window's is not, but each cell holds the window's exact share of samples (below), so the
// positions' distribution differs from the window's by less than a 1/1024 pixel shift.
constexpr int kTableCells = 1024;

}  // namespace

double PixelFilter::blackman_harris(double x, double width) {
    if (!(std::abs(x) <= 0.5 * width)) return 0.0;
    const double a = 2.0 * M_PI * (x / width + 0.5);
    return 0.35875 - 0.48829 * std::cos(a) + 0.14128 * std::cos(2 * a) - 0.01168 * std::cos(3 * a);
}

PixelFilter::PixelFilter(Kind kind, double width) : kind_(kind), width_(width) {
    if (!(width > 0 && width <= 3))
        throw Error("pixel_filter", "width must be in (0, 3] pixels, not " + std::to_string(width));
    if (kind == Kind::Box) {
        if (width != 1.0)
            throw Error("pixel_filter", "the box filter is 1 pixel wide (the pixel's own square)");
        return;
    }
    // Each cell's weight is the window's mean over it (Simpson's rule, exact to rounding on a
    // cell this small), so the table's cumulative distribution is the window's integral at
    // every cell boundary.
    std::vector<double> weights(kTableCells);
    for (int i = 0; i < kTableCells; ++i) {
        const double x0 = (double(i) / kTableCells - 0.5) * width;
        const double x1 = (double(i + 1) / kTableCells - 0.5) * width;
        weights[size_t(i)] =
            (blackman_harris(x0, width) + 4 * blackman_harris(0.5 * (x0 + x1), width) +
             blackman_harris(x1, width)) /
            6;
    }
    table_ = Distribution1D(std::move(weights));
}

double PixelFilter::sample_axis(double u) const {
    double pdf = 0;
    return 0.5 + (table_.sample_continuous(u, &pdf) - 0.5) * width_;
}

Vec2 PixelFilter::sample(const Vec2& u) const {
    if (kind_ == Kind::Box) return u;
    return {sample_axis(u.x()), sample_axis(u.y())};
}

double PixelFilter::pdf_axis(double x) const {
    if (kind_ == Kind::Box) return x >= -0.5 && x < 0.5 ? 1.0 : 0.0;
    const double t = x / width_ + 0.5;
    if (!(t >= 0 && t < 1)) return 0.0;
    return table_.pdf(t) / width_;
}

double PixelFilter::pdf(const Vec2& offset) const {
    return pdf_axis(offset.x() - 0.5) * pdf_axis(offset.y() - 0.5);
}

PixelFilter::Kind parse_pixel_filter_kind(const std::string& name) {
    if (name == "box") return PixelFilter::Kind::Box;
    if (name == "blackman_harris") return PixelFilter::Kind::BlackmanHarris;
    throw Error("pixel_filter", "type must be 'box' or 'blackman_harris', not '" + name + "'");
}

const char* pixel_filter_kind_name(PixelFilter::Kind kind) {
    return kind == PixelFilter::Kind::Box ? "box" : "blackman_harris";
}

}  // namespace ov9d
