#include "recipe_frame_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "bench_timing.h"
#include "cycles_runner.h"
#include "equal_quality.h"

namespace ov9d::bench {

Camera scaled_to_width(const Camera& camera, int width) {
    const double scale = double(width) / camera.width;
    Camera scaled = camera;
    scaled.K.topRows(2) *= scale;
    scaled.width = width;
    scaled.height = int(std::lround(camera.height * scale));
    return scaled;
}

void add_comparison_options(CLI::App& app, RecipeFrameComparison* c) {
    app.add_option("--spp", c->spp, "sample counts of the sweep");
    app.add_option("--ref-spp", c->ref_spp, "ov9d reference sample count");
    app.add_option("--cycles-ref-spp", c->cycles_ref_spp, "Cycles reference sample count");
    app.add_option("--out", c->out_dir, "scratch folder (emptied first)")->capture_default_str();
    app.add_option("--blender", c->blender, "Blender executable");
    app.add_flag("--no-cycles", c->no_cycles, "ov9d only");
    auto* om = app.add_flag(
        "--cycles-ov9d-material", c->cycles_ov9d_material,
        "Cycles renders ov9d's surface model (from nodes) instead of its Principled BSDF");
    app.add_flag("--lambert", c->lambert,
                 "both renderers with Lambert surfaces only (the model they share)")
        ->excludes(om);
    app.add_option("--filter", c->filter, "matched pixel filter: box1 or bh1.5")
        ->check(CLI::IsMember({"box1", "bh1.5"}))
        ->capture_default_str();
    add_adaptive_options(app, &c->adaptive);
}

namespace {

// The sweep's RMSE at each of its points against `reference` (an image or a float mean).
template <class Reference>
std::vector<SweepPoint> against(const std::vector<int>& sweep, const std::vector<Ov9dRun>& runs,
                                const Reference& reference) {
    std::vector<SweepPoint> out;
    for (size_t i = 0; i < sweep.size(); ++i)
        out.push_back({sweep[i], runs[i].rgb_s, rmse_levels(runs[i].image, reference)});
    return out;
}

// A frame of a few tens of milliseconds times badly once (the first touches of its memory, the
// host's jitter): its fastest of up to three runs, each the same image.
Ov9dRun timed(const RenderOv9d& render_ov9d, int spp, std::uint64_t seed,
              const AdaptiveSampling& adaptive) {
    Ov9dRun run = render_ov9d(spp, seed, adaptive);
    for (int k = 1; k < 3 && run.rgb_s < 1.0; ++k)
        run.rgb_s = std::min(run.rgb_s, render_ov9d(spp, seed, adaptive).rgb_s);
    return run;
}

}  // namespace

int compare_with_cycles(const RecipeFrameComparison& c, const RenderOv9d& render_ov9d,
                        const std::function<std::string()>& export_scene) {
    const AdaptiveSampling fixed;
    const Ov9dRun ov9d_ref = render_ov9d(c.ref_spp, 1, fixed);  // the sweep uses seed 0
    write_png(c.out_dir + "/ov9d_ref.png", ov9d_ref.image);
    std::printf("ov9d reference: %d spp, rgb %.1f s, mean level %.2f\n", c.ref_spp, ov9d_ref.rgb_s,
                mean_level(ov9d_ref.image));
    std::vector<Ov9dRun> ov9d_runs;
    const std::vector<int> sweep = bracketing_sweep(c.spp);
    for (int spp : sweep) {
        ov9d_runs.push_back(timed(render_ov9d, spp, 0, fixed));
        write_png(c.out_dir + "/ov9d_spp" + std::to_string(spp) + ".png", ov9d_runs.back().image);
    }
    const std::vector<SweepPoint> ov9d_own = against(sweep, ov9d_runs, ov9d_ref.image);
    const bool cycles = !c.no_cycles && blender_available(c.blender);
    std::vector<CyclesRun> cycles_runs;
    std::optional<CyclesRun> cycles_ref;
    LevelImage common;
    std::vector<SweepPoint> ov9d_common;
    CyclesSetup setup;
    if (cycles) {
        setup = cycles_setup(c.blender, c.script, export_scene(), c.out_dir, c.filter);
        setup.ov9d_material = c.cycles_ov9d_material;
        setup.lambert = c.lambert;
        cycles_ref = run_cycles(setup, c.cycles_ref_spp, 1);
        std::printf("Cycles reference: %d spp, render_s %.1f, mean level %.2f\n", c.cycles_ref_spp,
                    cycles_ref->render_s, mean_level(cycles_ref->image));
        const std::string picture = c.out_dir + "/references.png";
        write_png(picture, beside_with_difference(ov9d_ref.image, cycles_ref->image, 16.0));
        std::printf(
            "references apart: RMSE %.3f levels (each reference's own noise is about its RMSE at "
            "its sample count; the common reference is their mean); side by side (ov9d | Cycles "
            "| difference ×16, red: ov9d brighter): %s\n",
            rmse_levels(ov9d_ref.image, cycles_ref->image), picture.c_str());
        common = mean_image(ov9d_ref.image, cycles_ref->image);
        ov9d_common = against(sweep, ov9d_runs, common);
        for (int spp : c.spp) cycles_runs.push_back(run_cycles(setup, spp, 0));
    }
    Table table({"spp", "ov9d rgb s", "ov9d RMSE own", "ov9d RMSE common", "Cycles sampling s",
                 "Cycles RMSE own", "Cycles RMSE common"});
    for (size_t i = 0; i < sweep.size(); ++i) {
        std::vector<std::string> row{std::to_string(sweep[i]), fmt(ov9d_own[i].seconds),
                                     fmt(ov9d_own[i].rmse),
                                     cycles ? fmt(ov9d_common[i].rmse) : std::string()};
        const auto at = std::find(c.spp.begin(), c.spp.end(), sweep[i]);
        const size_t k = size_t(at - c.spp.begin());
        if (at != c.spp.end() && k < cycles_runs.size())
            row.insert(row.end(), {fmt(cycles_runs[k].sampling_s),
                                   fmt(rmse_levels(cycles_runs[k].image, cycles_ref->image)),
                                   fmt(rmse_levels(cycles_runs[k].image, common))});
        table.add(row);
    }
    std::printf("\nSweep (pixel filter %s, RMSE in 8-bit sRGB levels):\n", c.filter.c_str());
    table.print();
    if (!cycles) {
        std::printf("Cycles: skipped (%s)\n", c.no_cycles ? "--no-cycles" : "blender not found");
        return 0;
    }
    std::printf("\nEqual quality: ov9d's RGB time to reach Cycles' RMSE (log-log on its sweep):\n");
    Table eq(
        {"Cycles spp", "reference", "RMSE", "Cycles sampling s", "ov9d rgb s", "ratio (sampling)"});
    for (size_t i = 0; i < cycles_runs.size(); ++i)
        for (const bool own : {true, false}) {
            const double target = own ? rmse_levels(cycles_runs[i].image, cycles_ref->image)
                                      : rmse_levels(cycles_runs[i].image, common);
            const double t = seconds_to_reach(own ? ov9d_own : ov9d_common, target);
            const double ratio = cycles_runs[i].sampling_s / t;
            eq.add({std::to_string(c.spp[i]), own ? "own" : "common", fmt(target),
                    fmt(cycles_runs[i].sampling_s), std::isfinite(t) ? fmt(t) : "–",
                    std::isfinite(t) ? fmt(ratio) : "–"});
            print_bench_line(c.bench_name,
                             {{"filter", c.filter},
                              {"reference", own ? "own" : "common"},
                              {"cycles_spp", std::to_string(c.spp[i])},
                              {"rmse", fmt(target, 4)},
                              {"cycles_sampling_s", fmt(cycles_runs[i].sampling_s, 4)},
                              {"ov9d_rgb_s", fmt(t, 4)},
                              {"ratio_sampling_s", fmt(ratio, 4)}});
        }
    eq.print();
    if (c.adaptive.skip) return 0;
    const auto render_adaptive = [&](const AdaptiveSampling& a) {
        Ov9dRun run = timed(render_ov9d, c.adaptive.max_spp, 0, a);
        return AdaptiveRun{run.rgb_s, std::move(run.image), std::move(run.samples_per_pixel)};
    };
    compare_adaptive(c.adaptive, {c.adaptive_bench_name, "rgb"}, c.filter, c.out_dir,
                     render_adaptive, setup, {ov9d_ref.image, cycles_ref->image, common});
    return 0;
}

}  // namespace ov9d::bench
