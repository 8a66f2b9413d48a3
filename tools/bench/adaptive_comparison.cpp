#include "adaptive_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "bench_timing.h"
#include "equal_quality.h"

namespace ov9d::bench {

void add_adaptive_options(CLI::App& app, AdaptiveComparison* a) {
    app.add_flag("--no-adaptive", a->skip, "skip the adaptive-sampling comparison");
    app.add_option("--adaptive", a->thresholds,
                   "ov9d's adaptive noise thresholds, comma-separated (default: frame 16 … "
                   "0.125 levels, pixel 1 … 0.01)")
        ->check(CLI::Range(1e-6, 255.0))
        ->delimiter(',');
    app.add_option("--adaptive-error", a->error,
                   "ov9d's error measure: frame (least 8-bit error for the samples; threshold "
                   "in levels) or pixel (Cycles')")
        ->transform(CLI::CheckedTransformer(std::map<std::string, AdaptiveError>{
            {"frame", AdaptiveError::Frame}, {"pixel", AdaptiveError::Pixel}}));
    // Checked once every option is read, before any render: the two measures' scales differ.
    app.parse_complete_callback([a] {
        if (a->error == AdaptiveError::Pixel)
            for (const double t : a->thresholds)
                if (t > 1)
                    throw CLI::ValidationError("--adaptive",
                                               "the pixel measure's thresholds are at most 1");
    });
    app.add_option("--adaptive-max-spp", a->max_spp, "ov9d adaptive: most spp")
        ->check(CLI::PositiveNumber);
    app.add_option("--adaptive-min-spp", a->min_spp, "ov9d adaptive: first check")
        ->check(CLI::Range(2, 1 << 20));
    app.add_option("--cycles-threshold", a->cycles_threshold, "Cycles' noise threshold")
        ->check(CLI::Range(1e-6, 1.0));
    app.add_option("--cycles-adaptive-max", a->cycles_max_spp,
                   "Cycles adaptive: most spp per run, comma-separated")
        ->delimiter(',');
}

double mean_traced_spp(const std::vector<int>& samples_per_pixel) {
    double sum = 0;
    int traced = 0;
    for (int n : samples_per_pixel)
        if (n > 0) {
            sum += n;
            ++traced;
        }
    return traced > 0 ? sum / traced : 0.0;
}

Rgb8Image render_beside_samples(const Srgb8Image& render, const std::vector<int>& samples,
                                int max_spp) {
    const int W = render.width, H = render.height;
    Rgb8Image out;
    out.width = 2 * W;
    out.height = H;
    out.channels = 3;
    out.pixels.assign(size_t(out.width) * H * 3, 0);
    const double top = std::log2(double(std::max(2, max_spp)));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t p = size_t(y) * W + x;
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = render.rgb[3 * p + c];
            if (samples[p] <= 0) continue;
            const double t = std::clamp(std::log2(double(samples[p])) / top, 0.0, 1.0);
            const double rgb[3] = {std::clamp(2.0 * t, 0.0, 1.0),
                                   std::clamp(2.0 * t - 1.0, 0.0, 1.0),
                                   t < 0.5 ? 0.5 - t : 2.0 * t - 1.0};
            for (int c = 0; c < 3; ++c)
                out.at(W + x, y, c) = std::uint8_t(std::lround(255.0 * (0.15 + 0.85 * rgb[c])));
        }
    return out;
}

namespace {

const char* error_name(AdaptiveError e) {
    return e == AdaptiveError::Frame ? "frame" : "pixel";
}

struct ThresholdSweep {
    std::vector<SweepPoint> own, common;  // the sweep's order stands in for spp
};

ThresholdSweep sweep_thresholds(
    const AdaptiveComparison& a, const AdaptiveNames& names, const std::string& filter,
    const std::string& out_dir,
    const std::function<AdaptiveRun(const AdaptiveSampling&)>& render_ov9d,
    const AdaptiveReferences& refs) {
    std::vector<double> thresholds = a.thresholds;
    if (thresholds.empty())
        thresholds = a.error == AdaptiveError::Frame
                         ? std::vector<double>{16, 8, 4, 2, 1, 0.5, 0.25, 0.125}
                         : std::vector<double>{1, 0.64, 0.32, 0.16, 0.08, 0.04, 0.02, 0.01};
    std::sort(thresholds.begin(), thresholds.end(), std::greater<>());  // ascending time
    ThresholdSweep sweep;
    Table table({"ov9d threshold", "mean spp (traced px)", "ov9d " + names.ov9d_time + " s",
                 "RMSE own", "RMSE common"});
    for (size_t i = 0; i < thresholds.size(); ++i) {
        AdaptiveSampling adaptive;
        adaptive.noise_threshold = thresholds[i];
        adaptive.min_spp = a.min_spp;
        adaptive.error = a.error;
        const AdaptiveRun run = render_ov9d(adaptive);
        write_rgb_image(
            out_dir + "/adaptive_" + filter + "_threshold" + fmt(thresholds[i]) + ".png",
            render_beside_samples(run.image, run.samples_per_pixel, a.max_spp));
        sweep.own.push_back({int(i), run.seconds, rmse_levels(run.image, refs.ov9d)});
        sweep.common.push_back({int(i), run.seconds, rmse_levels(run.image, refs.common)});
        table.add({fmt(thresholds[i]), fmt(mean_traced_spp(run.samples_per_pixel)),
                   fmt(run.seconds), fmt(sweep.own.back().rmse), fmt(sweep.common.back().rmse)});
    }
    std::printf("\nAdaptive sampling, ov9d (%s error, at most %d spp, checks from %d):\n",
                error_name(a.error), a.max_spp, a.min_spp);
    table.print();
    std::printf(
        "pictures (the render, and beside it the samples per pixel from 1 dark blue to %d "
        "white on a log scale): %s/adaptive_%s_threshold*.png\n",
        a.max_spp, out_dir.c_str(), filter.c_str());
    return sweep;
}

}  // namespace

void compare_adaptive(const AdaptiveComparison& a, const AdaptiveNames& names,
                      const std::string& filter, const std::string& out_dir,
                      const std::function<AdaptiveRun(const AdaptiveSampling&)>& render_ov9d,
                      const CyclesSetup& fixed_setup, const AdaptiveReferences& refs) {
    const ThresholdSweep sweep = sweep_thresholds(a, names, filter, out_dir, render_ov9d, refs);
    CyclesSetup setup = fixed_setup;
    setup.adaptive_threshold = a.cycles_threshold;
    Table eq({"Cycles threshold / max spp", "reference", "RMSE", "Cycles sampling s",
              "ov9d " + names.ov9d_time + " s", "ratio (sampling)"});
    for (const int max_spp : a.cycles_max_spp) {
        const CyclesRun c = run_cycles(setup, max_spp, 0);
        for (const bool use_own : {true, false}) {
            const double target =
                use_own ? rmse_levels(c.image, refs.cycles) : rmse_levels(c.image, refs.common);
            const double t = seconds_to_reach(use_own ? sweep.own : sweep.common, target);
            const bool ok = std::isfinite(t);
            eq.add({fmt(a.cycles_threshold) + " / " + std::to_string(max_spp),
                    use_own ? "own" : "common", fmt(target), fmt(c.sampling_s), ok ? fmt(t) : "–",
                    ok ? fmt(c.sampling_s / t) : "–"});
            print_bench_line(names.bench_name, {{"filter", filter},
                                                {"reference", use_own ? "own" : "common"},
                                                {"ov9d_error", error_name(a.error)},
                                                {"cycles_threshold", fmt(a.cycles_threshold, 4)},
                                                {"cycles_max_spp", std::to_string(max_spp)},
                                                {"rmse", fmt(target, 4)},
                                                {"cycles_sampling_s", fmt(c.sampling_s, 4)},
                                                {"ov9d_" + names.ov9d_time + "_s", fmt(t, 4)},
                                                {"ratio_sampling_s", fmt(c.sampling_s / t, 4)}});
        }
    }
    std::printf(
        "\nEqual quality with adaptive sampling on both (ov9d's time read off its threshold "
        "sweep):\n");
    eq.print();
}

}  // namespace ov9d::bench
