// bench_rgb: ov9d's path tracer against Blender Cycles at equal quality on the cycles_frame.py
// frame (fuze.obj, 640×480, one area light, grey world, 2 threads), with the same clamp of
// indirect light (10, Cycles' default; before 2026-12-17 ov9d ran unclamped here) and the same
// pixel filter on both (--filter: box1 by default, or bh1.5, Cycles' own default).
//
// Each renderer renders a high-sample reference of its own (different seed from the sweep),
// then one frame per sample count of the sweep; the error of a frame is its RMSE against its
// own renderer's reference, in 8-bit sRGB levels over all pixels and channels. The time ov9d
// needs to reach the error Cycles reaches at each of its sample counts is read off ov9d's sweep
// by log-log interpolation.
//
// Materials are ov9d's own reading of the mesh: for OBJ/MTL it follows Blender's importer
// (F0 = 0.08·Ks, roughness 1 − √(Ns/1000); src/ov9d/render/shading.cpp), so both renderers
// shade fuze.obj's MTL alike; the mean levels printed for both references are a check.
//
// ov9d is swept with the camera background it gets by default (the environment, as in Cycles)
// and, on request, also with the world's constant colour as the background. For a constant world
// the frames are the same (checked); the second sweep shows whether render_rgb skips pixels
// nothing can cover in the default case too (it does since commit 17258ff).
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench_timing.h"
#include "cycles_frame_scene.h"
#include "cycles_runner.h"
#include "equal_quality.h"
#include "ov9d/core/error.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/environment.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/lights.h"
#include "ov9d/render/path_tracer.h"
#include "ov9d/render/pixel_filter.h"
#include "ov9d/render/shape_bvh.h"
#include "srgb8_image.h"

namespace ov9d::bench {
namespace {

struct Options {
    std::string mesh = OV9D_SOURCE_DIR "/tests/data/meshes/fuze.obj";
    double scale_to_mm = 1000.0;
    std::vector<int> spp{4, 8, 16, 32, 64, 128, 256};
    int ref_spp = 4096;
    int cycles_ref_spp = 2048;
    int threads = 2;
    int max_depth = 6;
    double min_seconds = 1.0;
    std::string out_dir = "/tmp/ov9d_bench_rgb";
    std::string blender = "blender";
    std::string script = OV9D_SOURCE_DIR "/tools/bench/cycles_frame.py";
    bool no_cycles = false;
    std::vector<std::string> backgrounds{"environment"};
    // Matched on both renderers: Cycles clamps indirect light at 10 by default and filters
    // pixels with Blackman–Harris at filter_width 1.5 (a 3-pixel window); --filter box1 sets both
    // to a 1-pixel box.
    double clamp_indirect = 10;
    std::string filter = "box1";
};

class Ov9dFrame {
  public:
    explicit Ov9dFrame(const Options& opt)
        : model_(load_model(opt.mesh, opt.scale_to_mm)), camera_(blender_camera()) {
        frame_ = cycles_frame(blender_world_from_model(opt.mesh), model_.info.bbox_size_mm);
        const auto t0 = Clock::now();
        shape_.emplace(device_, model_.mesh);
        scene_.emplace(device_, std::vector<RenderInstance>{{&*shape_, frame_.cam_from_model}},
                       std::vector<RectLight>{frame_.light});
        env_.emplace(frame_.world_radiance);
        lights_.emplace(*scene_, std::vector<PointLight>{}, *env_);
        setup_seconds_ = seconds_since(t0);
        settings_.max_depth = opt.max_depth;
        settings_.clamp_indirect = float(opt.clamp_indirect);
        settings_.filter = cycles_matched_filter(opt.filter, "--filter");
    }

    // `background`: "environment" or "constant" (the world's colour).
    RgbImage render(int spp, std::uint64_t seed, const std::string& background) const {
        RenderSettings s = settings_;
        s.spp = spp;
        s.seed = seed;
        Background bg;
        if (background == "constant") {
            bg.kind = Background::Kind::Constant;
            bg.color = frame_.world_radiance;
        }
        return render_rgb(*scene_, camera_, *lights_, *env_, bg, s);
    }
    double setup_seconds() const { return setup_seconds_; }
    size_t triangles() const { return model_.mesh.triangles.size(); }
    double diag_mm() const { return frame_.diag_mm; }

  private:
    EmbreeDevice device_;
    Model model_;
    Camera camera_;
    CyclesFrame frame_;
    std::optional<ShapeBvh> shape_;
    std::optional<FrameScene> scene_;
    std::optional<Environment> env_;
    std::optional<LightSet> lights_;
    RenderSettings settings_;
    double setup_seconds_ = 0;
};

std::string fmt_or_dash(double v, int precision = 3) {
    return std::isfinite(v) ? fmt(v, precision) : "–";
}

// ov9d's sample counts: the sweep's, and twice the last, so that the error Cycles reaches at
// its largest count stays inside ov9d's range (no extrapolation).
std::vector<int> ov9d_spp(const Options& opt) {
    std::vector<int> spp = opt.spp;
    if (!spp.empty()) spp.push_back(2 * spp.back());
    return spp;
}

SweepPoint measure_ov9d(const Ov9dFrame& ov9d, const Srgb8Image& ref, int spp,
                        const std::string& background, const Options& opt) {
    Srgb8Image img;
    const OthersLoad others;
    const RunTimes rt = time_repeated([&] { img = to_srgb8(ov9d.render(spp, 0, background)); },
                                      opt.min_seconds, 2, false);
    const SweepPoint p{spp, rt.median(), rmse_levels(img, ref)};
    write_png(opt.out_dir + "/ov9d_" + background + "_spp" + std::to_string(spp) + ".png", img);
    print_bench_line("rgb_ov9d", {{"background", background},
                                  {"spp", std::to_string(spp)},
                                  {"seconds", fmt(p.seconds, 4)},
                                  {"rmse", fmt(p.rmse, 4)},
                                  {"runs", std::to_string(rt.runs())},
                                  {"others_pct", fmt(others.percent(), 2)}});
    return p;
}

struct CyclesSweep {
    std::vector<CyclesRun> runs;
    std::vector<SweepPoint> render, sampling;  // by render_s and by the sampling time
};

void measure_cycles(const CyclesSetup& setup, const CyclesRun& ref, int spp, CyclesSweep* cs) {
    const OthersLoad others;
    CyclesRun r = run_cycles(setup, spp, 0);
    const double e = rmse_levels(r.image, ref.image);
    cs->render.push_back({spp, r.render_s, e});
    cs->sampling.push_back({spp, r.sampling_s, e});
    print_bench_line("rgb_cycles", {{"spp", std::to_string(spp)},
                                    {"render_s", fmt(r.render_s, 4)},
                                    {"sampling_s", fmt(r.sampling_s, 4)},
                                    {"process_s", fmt(r.process_s, 4)},
                                    {"rmse", fmt(e, 4)},
                                    {"others_pct", fmt(others.percent(), 2)}});
    cs->runs.push_back(std::move(r));
}

int run(const Options& opt) {
    std::filesystem::create_directories(opt.out_dir);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, opt.threads);
    std::printf(
        "# bench_rgb  (%s, %d threads, max_depth %d, clamp indirect %g, pixel filter %s on both; "
        "load average %.2f)\n",
        opt.mesh.c_str(), opt.threads, opt.max_depth, opt.clamp_indirect, opt.filter.c_str(),
        load_average_1min());
    const OthersLoad others_all;

    const Ov9dFrame ov9d(opt);
    std::printf("ov9d: %zu triangles, diag %.1f mm, setup (BVH, scene, lights) %.3f s\n",
                ov9d.triangles(), ov9d.diag_mm(), ov9d.setup_seconds());
    // For a constant world the two backgrounds give the same frame (checked here, on a
    // small one), so the reference is rendered with the faster.
    const bool same =
        ov9d.render(4, 1, "environment").linear == ov9d.render(4, 1, "constant").linear;
    std::printf("environment and constant backgrounds give identical frames: %s\n",
                same ? "yes" : "NO");
    const auto t0 = Clock::now();
    const Srgb8Image ov9d_ref =
        to_srgb8(ov9d.render(opt.ref_spp, 1, same ? "constant" : opt.backgrounds.at(0)));
    const double ov9d_ref_s = seconds_since(t0);
    write_png(opt.out_dir + "/ov9d_ref.png", ov9d_ref);
    std::printf("ov9d reference: %d spp in %.1f s (%s background), mean level %.2f\n", opt.ref_spp,
                ov9d_ref_s, same ? "constant" : opt.backgrounds.at(0).c_str(),
                mean_level(ov9d_ref));
    print_bench_line("rgb_ov9d_ref",
                     {{"spp", std::to_string(opt.ref_spp)}, {"seconds", fmt(ov9d_ref_s, 4)}});

    std::optional<CyclesSetup> cycles_setup;
    std::optional<CyclesRun> cycles_ref;
    if (!opt.no_cycles && blender_available(opt.blender)) {
        cycles_setup =
            ::ov9d::bench::cycles_setup(opt.blender, opt.script, opt.mesh, opt.out_dir, opt.filter);
        cycles_ref = run_cycles(*cycles_setup, opt.cycles_ref_spp, 1);
        std::printf("Cycles reference: %d spp, render_s %.1f, process %.1f s, mean level %.2f\n",
                    opt.cycles_ref_spp, cycles_ref->render_s, cycles_ref->process_s,
                    mean_level(cycles_ref->image));
        print_bench_line("rgb_cycles_ref", {{"spp", std::to_string(opt.cycles_ref_spp)},
                                            {"render_s", fmt(cycles_ref->render_s, 4)},
                                            {"process_s", fmt(cycles_ref->process_s, 4)}});
    } else if (!opt.no_cycles) {
        std::printf("Cycles: '%s' not found, skipped (apt-get install -y blender)\n",
                    opt.blender.c_str());
    }

    // The sweeps, interleaved sample count by sample count, so that a change in what else
    // runs on the machine hits both renderers alike.
    std::vector<std::vector<SweepPoint>> ov9d_sweeps(opt.backgrounds.size());
    CyclesSweep cycles;
    for (int spp : ov9d_spp(opt)) {
        for (size_t b = 0; b < opt.backgrounds.size(); ++b)
            ov9d_sweeps[b].push_back(measure_ov9d(ov9d, ov9d_ref, spp, opt.backgrounds[b], opt));
        if (cycles_ref && cycles.runs.size() < opt.spp.size())
            measure_cycles(*cycles_setup, *cycles_ref, spp, &cycles);
    }
    std::printf("other processes used %.0f%% of the CPUs over the whole benchmark\n",
                others_all.percent());

    std::printf(
        "\nSweep (RMSE against each renderer's own reference, 8-bit sRGB levels; "
        "seconds are medians of ≥ 2 ov9d runs, one Cycles run; others_pct in the BENCH lines is "
        "what other processes used meanwhile):\n");
    std::vector<std::string> header{"spp"};
    for (const std::string& bg : opt.backgrounds) {
        header.push_back("ov9d s (" + bg + ")");
        header.push_back("ov9d RMSE (" + bg + ")");
    }
    for (const char* h :
         {"Cycles render_s", "Cycles sampling s", "Cycles process s", "Cycles RMSE"})
        header.push_back(h);
    Table sweep(header);
    const std::vector<int> all_spp = ov9d_spp(opt);
    for (size_t i = 0; i < all_spp.size(); ++i) {
        std::vector<std::string> row{std::to_string(all_spp[i])};
        for (const auto& s : ov9d_sweeps) {
            row.push_back(fmt(s[i].seconds));
            row.push_back(fmt(s[i].rmse));
        }
        if (i < cycles.runs.size())
            for (const std::string& c :
                 {fmt(cycles.runs[i].render_s), fmt(cycles.runs[i].sampling_s),
                  fmt(cycles.runs[i].process_s), fmt(cycles.render[i].rmse)})
                row.push_back(c);
        sweep.add(row);
    }
    sweep.print();
    if (cycles.runs.empty()) return 0;

    std::printf(
        "Equal quality: ov9d's time to reach the RMSE Cycles reaches at each sample "
        "count (interpolated log-log on ov9d's sweep); speed-up = Cycles time ÷ ov9d "
        "time, with Cycles timed by render_s or by its sampling time:\n");
    std::vector<std::string> eq_header{"Cycles spp", "RMSE", "Cycles render_s",
                                       "Cycles sampling s"};
    for (const std::string& bg : opt.backgrounds) {
        eq_header.push_back("ov9d s (" + bg + ")");
        eq_header.push_back("speed-up render_s (" + bg + ")");
        eq_header.push_back("speed-up sampling (" + bg + ")");
    }
    Table eq(eq_header);
    for (size_t i = 0; i < cycles.render.size(); ++i) {
        const double target = cycles.render[i].rmse;
        std::vector<std::string> row{std::to_string(cycles.render[i].spp), fmt(target),
                                     fmt(cycles.render[i].seconds),
                                     fmt(cycles.sampling[i].seconds)};
        for (size_t b = 0; b < opt.backgrounds.size(); ++b) {
            const double t = seconds_to_reach(ov9d_sweeps[b], target);
            const double up_render = cycles.render[i].seconds / t;
            const double up_sampling = cycles.sampling[i].seconds / t;
            row.push_back(fmt_or_dash(t));
            row.push_back(fmt_or_dash(up_render));
            row.push_back(fmt_or_dash(up_sampling));
            print_bench_line("rgb_equal_quality",
                             {{"background", opt.backgrounds[b]},
                              {"cycles_spp", std::to_string(cycles.render[i].spp)},
                              {"rmse", fmt(target, 4)},
                              {"cycles_render_s", fmt(cycles.render[i].seconds, 4)},
                              {"cycles_sampling_s", fmt(cycles.sampling[i].seconds, 4)},
                              {"ov9d_s", fmt_or_dash(t, 4)},
                              {"speedup_render_s", fmt_or_dash(up_render, 4)},
                              {"speedup_sampling_s", fmt_or_dash(up_sampling, 4)}});
        }
        eq.add(row);
    }
    eq.print();
    return 0;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    using namespace ov9d::bench;
    Options opt;
    CLI::App app("bench_rgb: ov9d's path tracer against Blender Cycles at equal RMSE");
    app.add_option("--mesh", opt.mesh, "mesh file (cycles_frame.py's scene around it)");
    app.add_option("--scale", opt.scale_to_mm, "mesh unit in mm (1000 for metres)");
    app.add_option("--spp", opt.spp, "sample counts of the sweep");
    app.add_option("--ref-spp", opt.ref_spp, "ov9d reference sample count");
    app.add_option("--cycles-ref-spp", opt.cycles_ref_spp, "Cycles reference sample count");
    app.add_option("--threads", opt.threads, "ov9d threads (cycles_frame.py fixes Cycles' at 2)");
    app.add_option("--max-depth", opt.max_depth,
                   "ov9d surface interactions per path (6 = Cycles' 4 bounces, see README)");
    app.add_option("--min-seconds", opt.min_seconds, "timed seconds per ov9d sweep point");
    app.add_option("--out", opt.out_dir, "folder for the frames");
    app.add_option("--blender", opt.blender, "Blender executable");
    app.add_option("--script", opt.script, "cycles_frame.py");
    app.add_flag("--no-cycles", opt.no_cycles, "ov9d only");
    app.add_option("--clamp-indirect", opt.clamp_indirect,
                   "ov9d's clamp of indirect light (Cycles' default 10; 0 = off)");
    app.add_option("--filter", opt.filter, "pixel filter of both renderers: box1 or bh1.5");
    app.add_option("--background", opt.backgrounds,
                   "ov9d camera backgrounds to sweep: environment (default), constant")
        ->check(CLI::IsMember({"environment", "constant"}));
    CLI11_PARSE(app, argc, argv);
    try {
        return run(opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
