// Adaptive sampling: a pixel stops taking samples once its own estimate of its error falls below
// a noise threshold, so the samples go where the noise is (edges, penumbrae, highlights) rather
// than to flat regions that converged long before.
//
// The image is rendered in passes that end at fixed sample counts (min_spp, 2·min_spp, 4·min_spp,
// … and spp itself); after each, a pixel whose error is below the threshold converges, and it
// stops once it and its 8 neighbours have converged (render_rgb). The checks sit at power-of-two
// multiples because the sampler's (0,2)-sequence is balanced over exactly those prefixes; a pixel
// stopped in between would have spent samples without their stratification. The passes are
// barriers and every sample depends only on (pixel, sample index), so the image is the same for
// any thread count or tile order.
//
// Two measures of a pixel's error, two meanings of the threshold:
// - Pixel (the default): Cycles' measure, so a threshold means about what it means there (its
//   default, and BlenderProc's, is 0.01): the standard error of the pixel's mean summed over the
//   channels, divided by the square root of the mean's channel sum — the square root standing in
//   for the eye's roughly gamma-½ response, so dark pixels are not held to bright pixels'
//   absolute noise. Cycles estimates the standard error from the difference between the mean of
//   all samples and that of every other one; here it comes from the samples' variance. Every
//   pixel ends with about the same error, which costs samples ∝ its variance: for the frame's
//   total squared error that is no better than the same samples everywhere, and the gain over
//   fixed sampling is the pixels that have no noise at all.
// - Frame: the least squared error of the written 8-bit sRGB image for the samples spent. A
//   pixel of one-sample standard deviation σ (in 8-bit sRGB levels: the linear deviation times
//   the sRGB curve's slope at the mean, channels in quadrature; a channel whose mean is surely
//   above white, where the written value clips, counts nothing) lowers that error by about σ²/n²
//   per further sample after n; stopping all pixels at the same σ/n spends samples ∝ σ, which is
//   the optimum (Neyman's allocation), and leaves noisier pixels noisier than the rest. The
//   threshold is that σ/n, in levels.
#pragma once

#include <Eigen/Core>

#include "ov9d/render/color.h"

namespace ov9d {

enum class AdaptiveError { Pixel, Frame };

struct AdaptiveSampling {
    double noise_threshold = 0;  // 0: off, every pixel takes the frame's spp
    int min_spp = 16;            // samples every pixel takes before its first check
    AdaptiveError error = AdaptiveError::Pixel;

    bool enabled() const { return noise_threshold > 0; }
    // Where the pass after a pixel's first `taken` samples ends, of at most `max_spp`: min_spp,
    // then twice the samples so far, and max_spp last (max_spp at once when off).
    int pass_end(int taken, int max_spp) const;
};

// Running sums of one pixel's samples, in double: the sum of squares of thousands of float
// samples would lose the variance to cancellation in float.
class PixelMoments {
  public:
    void add(const Rgb& L) {
        const Eigen::Array3d l = L.cast<double>().array();
        sum_ += l;
        sum_sq_ += l * l;
        ++count_;
    }
    int count() const { return count_; }
    // The errors described above; +inf with fewer than two samples (no variance yet).
    double relative_error() const;     // Pixel
    double levels_per_sample() const;  // Frame: σ / n, 8-bit sRGB levels
    double error(AdaptiveError measure) const {
        return measure == AdaptiveError::Frame ? levels_per_sample() : relative_error();
    }

  private:
    Eigen::Array3d mean() const { return sum_ / double(count_); }
    // The unbiased sample variance, floored at 0 where rounding leaves a tiny negative.
    Eigen::Array3d variance() const;

    Eigen::Array3d sum_ = Eigen::Array3d::Zero(), sum_sq_ = Eigen::Array3d::Zero();
    int count_ = 0;
};

}  // namespace ov9d
