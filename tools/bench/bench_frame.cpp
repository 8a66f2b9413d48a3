// bench_frame: the whole dataset frame — path-traced RGB at the recipe's samples, every GT pass,
// PNG/JPEG encoding and atomic writing with the frame record, exactly what `ov9d render single`
// does per view — against Blender Cycles rendering the RGB alone, at equal quality, on the
// cycles_frame.py frame (fuze.obj, 640×480, one area light, grey world, 2 threads each).
//
// Both renderers run with the same pixel filter, once per filter of --filters: a 1-pixel box
// (box1) and Cycles' default Blackman–Harris, filter_width 1.5 (bh1.5; a 3-pixel window: Cycles
// doubles that width, ov9d's width is the window's). Quality is RMSE in 8-bit sRGB
// levels against each renderer's own high-sample reference, and against a common reference:
// the mean of the two, whose distance apart is printed so one can see they agree within noise.
// For each Cycles sample count, ov9d's full-frame time to reach Cycles' RMSE is read off ov9d's
// sweep (log-log), and the ratio is Cycles' time over that. Both clamp indirect samples at 10
// (Cycles' default; ov9d's recipe default follows it), and Cycles gets the mesh's textures decoded
// to linear floats (cycles_frame.py --linear-textures) so that both filter texels in linear
// values; the references are written side by side with their difference. Then both with adaptive
// sampling: ov9d over a sweep of noise thresholds, Cycles at BlenderProc's 0.01, compared the same
// way.
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "adaptive_comparison.h"
#include "bench_timing.h"
#include "cycles_frame_scene.h"
#include "cycles_runner.h"
#include "equal_quality.h"
#include "ov9d/core/error.h"
#include "ov9d/generate/dataset_session.h"
#include "ov9d/io/dataset_writer.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/environment.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/render/pixel_filter.h"
#include "ov9d/render/shape_bvh.h"
#include "srgb8_image.h"

namespace ov9d::bench {
namespace {

struct Options {
    std::string mesh = OV9D_SOURCE_DIR "/tests/data/meshes/fuze.obj";
    double scale_to_mm = 1000.0;
    std::vector<int> spp{16, 32, 64, 128};
    int recipe_spp = 64;  // scenes/oo3d9d_single.json's
    int ref_spp = 2048;
    int cycles_ref_spp = 1024;
    int threads = 2;
    int max_depth = 6;  // = Cycles' max_bounces 4 (tools/bench/README.md)
    float clamp_indirect = 10;
    int runs = 3;
    std::string rgb = ".jpg";
    std::string out_dir = "/tmp/ov9d_bench_frame";
    std::string blender = "blender";
    std::string script = OV9D_SOURCE_DIR "/tools/bench/cycles_frame.py";
    bool no_cycles = false;
    // Matched pixel filters, each run on both renderers: box1 (1-pixel box) and bh1.5
    // (Cycles' Blackman–Harris at filter_width 1.5: a 3-pixel window).
    std::vector<std::string> filters{"box1", "bh1.5"};
    // Adaptive sampling on both (adaptive_comparison.h).
    AdaptiveComparison adaptive;
    // Both renderers with a plain Lambert surface (the mesh's texture, no specular lobe): the
    // one material whose model is the same in both (Cycles' Diffuse BSDF at roughness 0), so
    // their references can agree within noise.
    bool lambert = false;
    // Cycles with ov9d's surface model built from its nodes (cycles_frame.py --ov9d-material):
    // the mesh's own material on both, in one model, so the references can agree.
    bool cycles_ov9d_material = false;
};

struct FrameTimes {
    double gt = 0, rgb = 0, write = 0;
    double total() const { return gt + rgb + write; }
};

class Ov9dFrame {
  public:
    explicit Ov9dFrame(const Options& opt)
        : opt_(opt), model_(load_model(opt.mesh, opt.scale_to_mm)), camera_(blender_camera()) {
        frame_ = cycles_frame(blender_world_from_model(opt.mesh), model_.info.bbox_size_mm);
        if (opt.lambert)
            for (Material& m : model_.mesh.materials) m.specular_weight = 0;  // no specular lobe
        shape_.emplace(device_, model_.mesh);
        env_.emplace(frame_.world_radiance);
        layout_.root = opt.out_dir + "/dataset";
        layout_.rgb_ext = opt.rgb;
    }

    // One full frame; the median of `runs` of each stage (a new im_id each run, as a dataset).
    // With `adaptive` on, `spp` is the most a pixel takes, and `samples` (if given) receives
    // the first run's samples per pixel.
    FrameTimes measure(int spp, int runs, Srgb8Image* image, std::uint64_t seed = 0,
                       const PixelFilter& filter = PixelFilter(),
                       const AdaptiveSampling& adaptive = AdaptiveSampling(),
                       std::vector<int>* samples = nullptr) {
        std::vector<double> gt, rgb, write;
        for (int r = 0; r < runs; ++r) {
            FrameSetup setup;
            setup.instances = {{&*shape_, frame_.cam_from_model, false}};
            setup.rect_lights = {frame_.light};
            setup.environment = &*env_;
            RenderSettings s;
            s.spp = spp;
            s.max_depth = opt_.max_depth;
            s.clamp_indirect = opt_.clamp_indirect;
            s.seed = seed;
            s.filter = filter;
            s.adaptive = adaptive;
            const FrameImages images = render_frame(device_, setup, camera_, s);
            if (r == 0 && samples) *samples = images.rgb_linear.samples_per_pixel;
            const auto t0 = Clock::now();
            const DepthImage depth =
                depth_mm_to_png(images.depth_mm, images.width, images.height, 0.1);
            const FrameImageFiles files = frame_image_files(images, depth);
            FrameRecord record;
            record.camera.K = camera_.K;
            record.camera.depth_scale = 0.1;
            SceneGtInstance gt_instance;
            gt_instance.obj_id = 1;
            gt_instance.cam_from_model = frame_.cam_from_model;
            record.gt = {gt_instance};
            record.gt_info = {images.objects[0].gt_info};
            write_frame(layout_, "train", "bench_000", next_im_++, files, record);
            write.push_back(seconds_since(t0));
            gt.push_back(images.timings.scene_s + images.timings.gt_s);
            rgb.push_back(images.timings.rgb_s);
            if (r == 0 && image) *image = to_srgb8(images.rgb_linear);
        }
        const auto median = [](std::vector<double> v) {
            std::sort(v.begin(), v.end());
            return v[v.size() / 2];
        };
        return {median(gt), median(rgb), median(write)};
    }

  private:
    const Options& opt_;
    EmbreeDevice device_;
    Model model_;
    Camera camera_;
    CyclesFrame frame_;
    std::optional<ShapeBvh> shape_;
    std::optional<Environment> env_;
    DatasetLayout layout_;
    int next_im_ = 0;
};

struct Sweeps {
    std::vector<SweepPoint> ov9d_own, ov9d_common;  // RMSE against its own / the common reference
    std::vector<CyclesRun> cycles;
};

// Each renderer's high-sample render at one filter, and their mean.
struct References {
    Srgb8Image ov9d, cycles;
    LevelImage common;  // their mean
};

References render_references(const Options& opt, const CyclesSetup& setup, const PixelFilter& pf,
                             Ov9dFrame* ov9d) {
    References refs;
    const auto t0 = Clock::now();
    ov9d->measure(opt.ref_spp, 1, &refs.ov9d, 1, pf);  // seed 1: the sweep's frames use seed 0
    std::printf("ov9d reference: %d spp in %.1f s, mean level %.2f\n", opt.ref_spp,
                seconds_since(t0), mean_level(refs.ov9d));
    const CyclesRun cycles_ref = run_cycles(setup, opt.cycles_ref_spp, 1);
    refs.cycles = cycles_ref.image;
    std::printf("Cycles reference: %d spp, render_s %.1f, mean level %.2f\n", opt.cycles_ref_spp,
                cycles_ref.render_s, mean_level(refs.cycles));
    refs.common = mean_image(refs.ov9d, refs.cycles);
    std::printf(
        "references apart: RMSE %.3f levels (each reference's own noise is about its RMSE at its "
        "sample count; the common reference is their mean)\n",
        rmse_levels(refs.ov9d, refs.cycles));
    const std::string picture = opt.out_dir + "/references_" + setup.filter + ".png";
    write_png(picture, beside_with_difference(refs.ov9d, refs.cycles, 16.0));
    std::printf(
        "references side by side (ov9d | Cycles | difference ×16, red: ov9d brighter): %s\n",
        picture.c_str());
    return refs;
}

// Both renderers at `filter`: their references, how far apart those are, the sweep, and the
// equal-quality table against each renderer's own reference and against the common one; then
// the same with adaptive sampling on both.
void equal_quality_at(const Options& opt, const std::string& filter, Ov9dFrame* ov9d) {
    const PixelFilter pf = cycles_matched_filter(filter, "--filters");
    std::printf("\n## Pixel filter %s (both renderers)\n", filter.c_str());
    CyclesSetup setup = cycles_setup(opt.blender, opt.script, opt.mesh, opt.out_dir, filter);
    setup.lambert = opt.lambert;
    setup.ov9d_material = opt.cycles_ov9d_material;
    setup.linear_textures = true;
    const References refs = render_references(opt, setup, pf, ov9d);
    const Srgb8Image &ov9d_ref = refs.ov9d, &cycles_ref = refs.cycles;
    const LevelImage& common = refs.common;

    Sweeps sw;
    // One point beyond each end, so Cycles' RMSEs stay inside ov9d's range.
    const std::vector<int> sweep = bracketing_sweep(opt.spp);
    Table table({"spp", "ov9d frame s", "ov9d RMSE own", "ov9d RMSE common", "Cycles render_s",
                 "Cycles sampling s", "Cycles RMSE own", "Cycles RMSE common"});
    for (size_t i = 0; i < sweep.size(); ++i) {
        Srgb8Image img;
        const FrameTimes t = ov9d->measure(sweep[i], 2, &img, 0, pf);
        sw.ov9d_own.push_back({sweep[i], t.total(), rmse_levels(img, ov9d_ref)});
        sw.ov9d_common.push_back({sweep[i], t.total(), rmse_levels(img, common)});
        std::vector<std::string> row{std::to_string(sweep[i]), fmt(t.total()),
                                     fmt(sw.ov9d_own.back().rmse), fmt(sw.ov9d_common.back().rmse)};
        if (std::find(opt.spp.begin(), opt.spp.end(), sweep[i]) != opt.spp.end()) {
            sw.cycles.push_back(run_cycles(setup, sweep[i], 0));
            const CyclesRun& c = sw.cycles.back();
            for (const std::string& v :
                 {fmt(c.render_s), fmt(c.sampling_s), fmt(rmse_levels(c.image, cycles_ref)),
                  fmt(rmse_levels(c.image, common))})
                row.push_back(v);
        }
        table.add(row);
    }
    std::printf("\nSweep (RMSE in 8-bit sRGB levels):\n");
    table.print();

    std::printf(
        "\nEqual quality: ov9d's full-frame time to reach the RMSE Cycles reaches (log-log on "
        "ov9d's sweep); ratio = Cycles' time ÷ ov9d's full frame:\n");
    Table eq({"Cycles spp", "reference", "RMSE", "Cycles render_s", "Cycles sampling s",
              "ov9d full frame s", "ratio (render_s)", "ratio (sampling)"});
    for (size_t i = 0; i < sw.cycles.size(); ++i)
        for (const bool own : {true, false}) {
            const CyclesRun& c = sw.cycles[i];
            const double target =
                own ? rmse_levels(c.image, cycles_ref) : rmse_levels(c.image, common);
            const double t = seconds_to_reach(own ? sw.ov9d_own : sw.ov9d_common, target);
            const double by_render = c.render_s / t, by_sampling = c.sampling_s / t;
            const bool ok = std::isfinite(t);
            eq.add({std::to_string(opt.spp[i]), own ? "own" : "common", fmt(target),
                    fmt(c.render_s), fmt(c.sampling_s), ok ? fmt(t) : "–",
                    ok ? fmt(by_render) : "–", ok ? fmt(by_sampling) : "–"});
            print_bench_line("frame_equal_quality", {{"filter", filter},
                                                     {"reference", own ? "own" : "common"},
                                                     {"cycles_spp", std::to_string(opt.spp[i])},
                                                     {"rmse", fmt(target, 4)},
                                                     {"cycles_render_s", fmt(c.render_s, 4)},
                                                     {"cycles_sampling_s", fmt(c.sampling_s, 4)},
                                                     {"ov9d_frame_s", fmt(t, 4)},
                                                     {"ratio_render_s", fmt(by_render, 4)},
                                                     {"ratio_sampling_s", fmt(by_sampling, 4)}});
        }
    eq.print();
    if (opt.adaptive.skip) return;
    const auto render_adaptive = [&](const AdaptiveSampling& a) {
        AdaptiveRun run;
        run.seconds =
            ov9d->measure(opt.adaptive.max_spp, 2, &run.image, 0, pf, a, &run.samples_per_pixel)
                .total();
        return run;
    };
    compare_adaptive(opt.adaptive, {"frame_adaptive_equal_quality", "frame"}, filter, opt.out_dir,
                     render_adaptive, setup, {refs.ov9d, refs.cycles, refs.common});
}

int run(const Options& opt) {
    std::filesystem::remove_all(opt.out_dir);
    std::filesystem::create_directories(opt.out_dir);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, opt.threads);
    std::printf(
        "# bench_frame  (%s, %d threads, max_depth %d, clamp indirect %g, rgb %s; load "
        "average %.2f)\n",
        opt.mesh.c_str(), opt.threads, opt.max_depth, opt.clamp_indirect, opt.rgb.c_str(),
        load_average_1min());
    const OthersLoad others_all;
    Ov9dFrame ov9d(opt);

    // The recipe's frame: stage shares.
    const FrameTimes recipe = ov9d.measure(opt.recipe_spp, opt.runs, nullptr);
    std::printf("\nFull frame at the recipe's %d spp (median of %d):\n", opt.recipe_spp, opt.runs);
    Table shares({"stage", "seconds", "share"});
    const auto pct = [&](double s) { return fmt(100 * s / recipe.total(), 3) + " %"; };
    shares.add({"GT passes (depth, masks, NOCS, counts)", fmt(recipe.gt, 3), pct(recipe.gt)});
    shares.add({"RGB path tracing", fmt(recipe.rgb, 3), pct(recipe.rgb)});
    shares.add({"encode + write (RGB, depth, NOCS, masks, record)", fmt(recipe.write, 3),
                pct(recipe.write)});
    shares.add({"frame", fmt(recipe.total(), 3), "100 %"});
    shares.print();
    std::printf("frames/s: %.2f\n", 1 / recipe.total());
    print_bench_line("frame_recipe", {{"spp", std::to_string(opt.recipe_spp)},
                                      {"gt_s", fmt(recipe.gt, 4)},
                                      {"rgb_s", fmt(recipe.rgb, 4)},
                                      {"write_s", fmt(recipe.write, 4)},
                                      {"frames_per_s", fmt(1 / recipe.total(), 4)}});

    if (opt.no_cycles || !blender_available(opt.blender)) {
        std::printf("Cycles: skipped (%s)\n", opt.no_cycles ? "--no-cycles" : "blender not found");
        return 0;
    }
    for (const std::string& filter : opt.filters) equal_quality_at(opt, filter, &ov9d);
    std::printf("other processes used %.0f%% of the CPUs over the whole benchmark\n",
                others_all.percent());
    return 0;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    using namespace ov9d::bench;
    Options opt;
    CLI::App app("bench_frame: ov9d's whole dataset frame against Cycles' RGB at equal RMSE");
    app.add_option("--mesh", opt.mesh, "mesh file (cycles_frame.py's scene around it)");
    app.add_option("--scale", opt.scale_to_mm, "mesh unit in mm (1000 for metres)");
    app.add_option("--spp", opt.spp, "sample counts of the sweep");
    app.add_option("--recipe-spp", opt.recipe_spp, "samples of the stage-share measurement");
    app.add_option("--ref-spp", opt.ref_spp, "ov9d reference sample count");
    app.add_option("--cycles-ref-spp", opt.cycles_ref_spp, "Cycles reference sample count");
    app.add_option("--clamp-indirect", opt.clamp_indirect, "ov9d's clamp (Cycles' default 10)");
    app.add_option("--max-depth", opt.max_depth,
                   "ov9d's surface interactions per path (6 = "
                   "Cycles' max_bounces 4; 2: direct light only)");
    app.add_option("--runs", opt.runs, "runs per stage-share measurement");
    app.add_option("--rgb", opt.rgb, "RGB file type: .jpg (the recipe's) or .png");
    app.add_option("--out", opt.out_dir, "scratch folder (emptied first)");
    app.add_option("--blender", opt.blender, "Blender executable");
    app.add_flag("--no-cycles", opt.no_cycles, "ov9d only");
    app.add_flag("--lambert", opt.lambert, "both renderers with a Lambert surface (same model)");
    app.add_flag("--cycles-ov9d-material", opt.cycles_ov9d_material,
                 "Cycles renders ov9d's surface model (from nodes), the mesh's own material")
        ->excludes("--lambert");
    app.add_option("--filters", opt.filters, "matched pixel filters: box1, bh1.5 (default both)")
        ->delimiter(',');
    add_adaptive_options(app, &opt.adaptive);
    CLI11_PARSE(app, argc, argv);
    try {
        return run(opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
