// bench_multi_frame: one multi-object frame of the OO3D-9D recipe (scenes/oo3d9d_multi.json:
// the example objects settled in the textured room, the ceiling panel and the point light),
// ov9d's path tracer against Blender Cycles on the same frame at equal RMSE, as bench_frame
// does for the single-object frame: each renderer against its own high-sample reference, 8-bit
// sRGB, ov9d's RGB time to reach the RMSE Cycles reaches at each of its sample counts. Both use
// a 1-pixel box filter, clamp indirect light at the recipe's 10, and trace the recipe's depth
// (Cycles' max_bounces = ov9d's max_depth − 2). The frame is scaled to --width (the camera's
// intrinsics with it) to keep the run short; the scene is the recipe's at any size.
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench_timing.h"
#include "cycles_runner.h"
#include "cycles_scene_export.h"
#include "equal_quality.h"
#include "ov9d/generate/capture_camera.h"
#include "ov9d/generate/object_library.h"
#include "ov9d/generate/room.h"
#include "ov9d/generate/scene_physics.h"
#include "ov9d/generate/settled_scene.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/scene/multi_recipe.h"
#include "srgb8_image.h"

namespace ov9d::bench {
namespace {

struct Options {
    std::string recipe = OV9D_SOURCE_DIR "/scenes/oo3d9d_multi.json";
    std::string objects = OV9D_SOURCE_DIR "/examples/objects";
    int scene = 0;
    int width = 320;
    std::vector<int> spp{16, 32, 64, 128};
    int ref_spp = 1024, cycles_ref_spp = 1024;
    int threads = 2;
    std::string out_dir = "/tmp/ov9d_bench_multi_frame";
    std::string blender = "blender";
    std::string script = OV9D_SOURCE_DIR "/tools/bench/cycles_multi.py";
    bool no_cycles = false;
};

// The recipe's scene `index`, settled, with the camera of its first capture, as the dataset
// draws and accepts it.
struct BenchScene {
    MultiRecipe recipe;
    EmbreeDevice device;
    std::optional<ObjectLibrary> library;
    MultiScene draw;
    SceneSettling settling;
    std::optional<SettledScene> settled;
    Camera camera;
    Mesh room, ceiling;
};

void build_scene(const Options& opt, BenchScene* s) {
    s->recipe = read_multi_recipe(opt.recipe);
    s->library.emplace(s->device, open_object_set(opt.objects), "", false);
    s->draw = sample_multi_scene(s->recipe, s->library->size(), 0, s->recipe.seed, opt.scene);
    std::vector<const LoadedObject*> slots;
    for (int index : s->draw.objects) slots.push_back(s->library->get(index));
    s->settling = settle_scene(s->recipe, s->recipe.seed, opt.scene, s->draw, slots);
    s->room = room_mesh(s->recipe.room, room_texture(s->draw.room_texture, {}));
    s->ceiling = ceiling_light_mesh(s->recipe.lights.ceiling, s->draw.ceiling.radiance());
    s->settled.emplace(s->device, s->recipe, s->draw, s->settling.objects,
                       room_texture(s->draw.room_texture, {}));
    s->camera =
        accepted_capture_camera(s->device, s->recipe, *s->settled, s->recipe.seed, opt.scene, 0);
    const double scale = double(opt.width) / s->recipe.camera.width;
    s->camera.K.topRows(2) *= scale;
    s->camera.width = opt.width;
    s->camera.height = int(std::lround(s->recipe.camera.height * scale));
}

struct Ov9dRun {
    double rgb_s = 0;
    Srgb8Image image;
};

Ov9dRun render_ov9d(const BenchScene& s, int spp, std::uint64_t seed) {
    RenderSettings settings;
    settings.spp = spp;
    settings.max_depth = s.recipe.max_depth;
    settings.clamp_indirect = float(s.recipe.clamp_indirect);
    settings.seed = seed;
    settings.lights_visible_to_camera = true;
    const FrameImages images =
        render_frame(s.device, s.settled->frame_setup(s.camera.cam_from_world), s.camera, settings);
    return {images.timings.rgb_s, to_srgb8(images.rgb_linear)};
}

// The room, the ceiling panel and the settled objects as the renderer sees them.
std::string export_for_blender(const Options& opt, const BenchScene& s) {
    std::vector<ExportedSurface> surfaces = {{"room", &s.room, &s.room.materials, {}},
                                             {"ceiling", &s.ceiling, &s.ceiling.materials, {}}};
    for (size_t i = 0; i < s.settling.objects.size(); ++i) {
        const PlacedObject& o = s.settling.objects[i];
        surfaces.push_back({"object" + std::to_string(i), &o.object->model.mesh, &o.materials,
                            o.world_from_model});
    }
    ExportedPointLight light{s.draw.point_light.position_world, s.draw.point_light.color,
                             s.recipe.lights.point.power_w};
    return write_cycles_scene(opt.out_dir + "/blender", surfaces, light, s.camera,
                              {s.recipe.max_depth - 2, s.recipe.clamp_indirect});
}

int run(const Options& opt) {
    std::filesystem::remove_all(opt.out_dir);
    std::filesystem::create_directories(opt.out_dir);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, opt.threads);
    const OthersLoad others;
    BenchScene s;
    build_scene(opt, &s);
    std::printf(
        "# bench_multi_frame (%s scene %d: %zu objects settled, %d×%d, %d threads, max_depth %d, "
        "clamp indirect %g, box filter 1 px)\n",
        opt.recipe.c_str(), opt.scene, s.settling.objects.size(), s.camera.width, s.camera.height,
        opt.threads, s.recipe.max_depth, s.recipe.clamp_indirect);
    const Ov9dRun ov9d_ref = render_ov9d(s, opt.ref_spp, 1);  // the sweep uses seed 0
    write_png(opt.out_dir + "/ov9d_ref.png", ov9d_ref.image);
    std::printf("ov9d reference: %d spp, rgb %.1f s, mean level %.2f\n", opt.ref_spp,
                ov9d_ref.rgb_s, mean_level(ov9d_ref.image));
    std::vector<SweepPoint> ov9d_sweep;
    std::vector<int> sweep = opt.spp;
    sweep.push_back(2 * opt.spp.back());  // so Cycles' last RMSE stays inside ov9d's range
    for (int spp : sweep) {
        const Ov9dRun r = render_ov9d(s, spp, 0);
        ov9d_sweep.push_back({spp, r.rgb_s, rmse_levels(r.image, ov9d_ref.image)});
    }
    const bool cycles = !opt.no_cycles && blender_available(opt.blender);
    std::vector<CyclesRun> cycles_runs;
    std::optional<CyclesRun> cycles_ref;
    if (cycles) {
        const CyclesSetup setup =
            cycles_setup(opt.blender, opt.script, export_for_blender(opt, s), opt.out_dir);
        cycles_ref = run_cycles(setup, opt.cycles_ref_spp, 1);
        std::printf("Cycles reference: %d spp, render_s %.1f, mean level %.2f\n",
                    opt.cycles_ref_spp, cycles_ref->render_s, mean_level(cycles_ref->image));
        for (int spp : opt.spp) cycles_runs.push_back(run_cycles(setup, spp, 0));
    }
    Table table({"spp", "ov9d rgb s", "ov9d RMSE", "Cycles sampling s", "Cycles RMSE"});
    for (size_t i = 0; i < sweep.size(); ++i) {
        std::vector<std::string> row{std::to_string(sweep[i]), fmt(ov9d_sweep[i].seconds),
                                     fmt(ov9d_sweep[i].rmse)};
        if (i < cycles_runs.size())
            row.insert(row.end(), {fmt(cycles_runs[i].sampling_s),
                                   fmt(rmse_levels(cycles_runs[i].image, cycles_ref->image))});
        table.add(row);
    }
    std::printf("\nSweep (RMSE in 8-bit sRGB levels against each renderer's own reference):\n");
    table.print();
    if (!cycles) {
        std::printf("Cycles: skipped (%s)\n", opt.no_cycles ? "--no-cycles" : "blender not found");
        return 0;
    }
    std::printf("\nEqual quality: ov9d's RGB time to reach Cycles' RMSE (log-log on its sweep):\n");
    Table eq({"Cycles spp", "RMSE", "Cycles sampling s", "ov9d rgb s", "ratio (sampling)"});
    for (size_t i = 0; i < cycles_runs.size(); ++i) {
        const double target = rmse_levels(cycles_runs[i].image, cycles_ref->image);
        const double t = seconds_to_reach(ov9d_sweep, target);
        const double ratio = cycles_runs[i].sampling_s / t;
        eq.add({std::to_string(opt.spp[i]), fmt(target), fmt(cycles_runs[i].sampling_s),
                std::isfinite(t) ? fmt(t) : "–", std::isfinite(t) ? fmt(ratio) : "–"});
        print_bench_line("multi_frame_equal_quality",
                         {{"filter", "box1"},
                          {"cycles_spp", std::to_string(opt.spp[i])},
                          {"rmse", fmt(target, 4)},
                          {"cycles_sampling_s", fmt(cycles_runs[i].sampling_s, 4)},
                          {"ov9d_rgb_s", fmt(t, 4)},
                          {"ratio_sampling_s", fmt(ratio, 4)}});
    }
    eq.print();
    std::printf("other processes used %.0f%% of the CPUs over the whole benchmark\n",
                others.percent());
    return 0;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    using namespace ov9d::bench;
    Options opt;
    CLI::App app("bench_multi_frame: a multi-object frame, ov9d against Cycles at equal RMSE");
    app.add_option("--recipe", opt.recipe, "multi-object recipe")->capture_default_str();
    app.add_option("--objects", opt.objects, "object set")->capture_default_str();
    app.add_option("--scene", opt.scene, "scene index")->capture_default_str();
    app.add_option("--width", opt.width, "frame width (intrinsics scaled)")->capture_default_str();
    app.add_option("--spp", opt.spp, "sample counts of the sweep");
    app.add_option("--ref-spp", opt.ref_spp, "ov9d reference sample count");
    app.add_option("--cycles-ref-spp", opt.cycles_ref_spp, "Cycles reference sample count");
    app.add_option("--out", opt.out_dir, "scratch folder (emptied first)");
    app.add_option("--blender", opt.blender, "Blender executable");
    app.add_flag("--no-cycles", opt.no_cycles, "ov9d only");
    CLI11_PARSE(app, argc, argv);
    try {
        return run(opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
