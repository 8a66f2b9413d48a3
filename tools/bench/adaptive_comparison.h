// Adaptive sampling on both renderers against the same references (bench_frame and the
// recipe-frame benches): ov9d's sweep of noise thresholds gives (time, RMSE) points, and for each
// Cycles run at its threshold (BlenderProc's 0.01) ov9d's time to the same RMSE is read off that
// sweep, log-log, as for fixed sample counts. Cycles takes at least ⌈16 / t^0.3⌉ samples at
// threshold t (64 at 0.01) before its first check, so at a cap of 50 it samples every pixel 50
// times; ov9d's first check is the sweep's own (min_spp).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cycles_runner.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/render/adaptive_sampling.h"
#include "srgb8_image.h"

namespace ov9d::bench {

struct AdaptiveComparison {
    // ov9d's measure: "frame" (the least 8-bit error for the samples) or "pixel" (Cycles').
    AdaptiveError error = AdaptiveError::Frame;
    // ov9d's sweep (empty: the measure's default); the coarse end is there so that it brackets
    // Cycles at a cap of 50 from above on noisy frames.
    std::vector<double> thresholds;
    int max_spp = 1024, min_spp = 16;  // ov9d's per pixel
    double cycles_threshold = 0.01;
    std::vector<int> cycles_max_spp{50, 1024};  // one Cycles run each (BOP's recipes cap at 50)
    bool skip = false;
};

// --adaptive, --adaptive-error, --adaptive-max-spp, --adaptive-min-spp, --cycles-threshold,
// --cycles-adaptive-max, --no-adaptive.
void add_adaptive_options(CLI::App& app, AdaptiveComparison* a);

// One ov9d render with adaptive sampling: the time the caller measures (a full frame, or the
// RGB pass alone), the image and its samples per pixel.
struct AdaptiveRun {
    double seconds = 0;
    Srgb8Image image;
    std::vector<int> samples_per_pixel;
};

// What the output calls things: the BENCH tag (e.g. frame_adaptive_equal_quality) and what
// ov9d's time is ("frame": its BENCH key ov9d_frame_s; "rgb": ov9d_rgb_s).
struct AdaptiveNames {
    std::string bench_name;
    std::string ov9d_time = "frame";
};

// The references the fixed-sample comparison rendered: each renderer's own and their mean.
struct AdaptiveReferences {
    const Srgb8Image& ov9d;
    const Srgb8Image& cycles;
    const LevelImage& common;
};

// Prints ov9d's threshold sweep (with a picture of each render beside its samples per pixel in
// `out_dir`), then the equal-quality table against Cycles' adaptive runs, one BENCH line per
// Cycles cap and reference.
void compare_adaptive(const AdaptiveComparison& a, const AdaptiveNames& names,
                      const std::string& filter, const std::string& out_dir,
                      const std::function<AdaptiveRun(const AdaptiveSampling&)>& render_ov9d,
                      const CyclesSetup& fixed_setup, const AdaptiveReferences& refs);

// Samples per pixel over the pixels that took any (the rest of the frame is background known
// without sampling).
double mean_traced_spp(const std::vector<int>& samples_per_pixel);

// The render and, to its right, its samples per pixel on a log scale: black where none were
// taken, then dark blue (1) through red to white (max_spp).
Rgb8Image render_beside_samples(const Srgb8Image& render, const std::vector<int>& samples,
                                int max_spp);

}  // namespace ov9d::bench
