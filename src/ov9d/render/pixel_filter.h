// The pixel filter, by filter importance sampling: each sample's position in the image plane is
// drawn from the filter's own density, so every sample weighs the same and a pixel is the plain
// mean of its samples (no negative lobes, no weights to normalise, nothing shared between
// pixels, hence the same bytes on any number of threads). Both filters are separable products of
// one 1D density per axis, as Cycles' are.
//   - Box of width 1 (ov9d's default): uniform over the pixel's own square.
//   - Blackman–Harris of width w: the 4-term Blackman–Harris window over [−w/2, w/2] about the
//     pixel's centre, so samples reach into the neighbours. Cycles doubles the width it is given
//     for this filter, so its default (filter_width 1.5) is w = 3 here.
#pragma once

#include <string>

#include "ov9d/core/transform.h"
#include "ov9d/render/distribution.h"

namespace ov9d {

class PixelFilter {
  public:
    enum class Kind { Box, BlackmanHarris };

    PixelFilter() = default;  // the 1-pixel box
    // Throws ov9d::Error unless 0 < width <= 3 (the renderer's pixel coverage has a 1-pixel
    // margin, which a filter reaching further than 1.5 pixels from the centre would leave) and,
    // for the box, width == 1.
    PixelFilter(Kind kind, double width);

    Kind kind() const { return kind_; }
    double width() const { return width_; }

    // A sample's position relative to the pixel's top-left corner, in pixels, from u in [0, 1)².
    // The box returns u itself, bit for bit.
    Vec2 sample(const Vec2& u) const;
    // The density of a position relative to the top-left corner (per pixel²).
    double pdf(const Vec2& offset) const;

    // The 1D Blackman–Harris window of width w at x ∈ [−w/2, w/2] (0 outside), unnormalised.
    static double blackman_harris(double x, double width);

  private:
    double sample_axis(double u) const;
    double pdf_axis(double x) const;  // x relative to the pixel's centre

    Kind kind_ = Kind::Box;
    double width_ = 1.0;
    Distribution1D table_;  // the window over [0, 1) ↦ [−w/2, w/2]
};

// "box" or "blackman_harris"; throws ov9d::Error naming the accepted names.
PixelFilter::Kind parse_pixel_filter_kind(const std::string& name);
const char* pixel_filter_kind_name(PixelFilter::Kind kind);

}  // namespace ov9d
