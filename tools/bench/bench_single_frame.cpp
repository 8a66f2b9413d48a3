// bench_single_frame: one frame of the OO3D-9D single-object recipe (scenes/oo3d9d_single.json:
// an example object seen by view V's camera, lit by that view's area lights and constant sky, in
// front of its background colour) exactly as `ov9d render single` draws it, ov9d's path tracer
// against Blender Cycles on the same frame at equal RMSE (recipe_frame_bench.h). Both use the
// recipe's 1-pixel box filter, clamp indirect light at its 10 and trace its depth (Cycles'
// max_bounces = ov9d's max_depth − 2); Cycles' lights are invisible to the camera, as ov9d's are
// in a dataset. The frame is scaled to --width (the intrinsics with it) to keep the run short.
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "bench_timing.h"
#include "cycles_runner.h"
#include "cycles_scene_export.h"
#include "ov9d/core/error.h"
#include "ov9d/generate/single_frame.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/scene/single_recipe.h"
#include "recipe_frame_bench.h"

namespace ov9d::bench {
namespace {

struct Options {
    std::string recipe = OV9D_SOURCE_DIR "/scenes/oo3d9d_single.json";
    std::string objects = OV9D_SOURCE_DIR "/examples/objects";
    std::string object;  // a name in the set; "" = the first
    int view = 0;
    int width = 320;
    int threads = 2;
    RecipeFrameComparison cmp;
    Options() {
        cmp.bench_name = "single_frame_equal_quality";
        cmp.adaptive_bench_name = "single_frame_adaptive_equal_quality";
        cmp.out_dir = "/tmp/ov9d_bench_single_frame";
    }
};

// The recipe's view of one object, as the dataset renders it; world = the model frame (mm).
struct BenchFrame {
    SingleRecipe recipe;
    EmbreeDevice device;
    std::string name;
    Model model;
    std::optional<ShapeBvh> shape;
    std::optional<SingleFrame> frame;
    Camera camera;  // the view's, scaled to --width
};

void build_frame(const Options& opt, BenchFrame* f) {
    f->recipe = read_single_recipe(opt.recipe);
    if (f->recipe.background.type != BackgroundType::Constant)
        throw Error(opt.recipe, "bench_single_frame exports a constant background only");
    const ObjectSet set = open_object_set(opt.objects);
    const ObjectEntry* entry = set.objects.empty() ? nullptr : &set.objects.front();
    for (const ObjectEntry& e : set.objects)
        if (e.name == opt.object) entry = &e;
    if (!entry || (!opt.object.empty() && entry->name != opt.object))
        throw Error(opt.objects, "has no object " + (opt.object.empty() ? "at all" : opt.object));
    f->name = entry->name;
    f->model = load_model(entry->mesh_path, entry->unit_request());
    if (opt.cmp.lambert)
        for (Material& m : f->model.mesh.materials) m.specular_weight = 0;  // no specular lobe
    f->shape.emplace(f->device, f->model.mesh);
    f->frame.emplace(f->device, f->recipe, f->model.info, *f->shape, object_key(entry->name),
                     opt.view, RecipeAssets{});
    if (!f->frame->setup().point_lights.empty())
        throw Error(opt.recipe, "bench_single_frame exports area lights only, not point lights");
    f->camera = scaled_to_width(f->frame->camera(), opt.width);
}

Ov9dRun render_ov9d(const Options& opt, const BenchFrame& f, int spp, std::uint64_t seed,
                    const AdaptiveSampling& adaptive) {
    RenderSettings settings = f.frame->settings();
    settings.spp = spp;
    settings.seed = seed;
    settings.adaptive = adaptive;
    settings.filter = cycles_matched_filter(opt.cmp.filter, "--filter");
    const FrameImages images = render_frame(f.device, f.frame->setup(), f.camera, settings);
    return {images.timings.rgb_s, to_srgb8(images.rgb_linear), images.rgb_linear.samples_per_pixel};
}

// The object, its area lights back in the world, the sky and the background colour.
std::string export_for_blender(const Options& opt, const BenchFrame& f) {
    const FrameSetup& setup = f.frame->setup();
    const RigidTransform world_from_cam = f.camera.cam_from_world.inverse();
    ExportedLights lights;
    for (const RectLight& r : setup.rect_lights)
        lights.rects.push_back({world_from_cam * r.corner, world_from_cam.rotate(r.edge_u),
                                world_from_cam.rotate(r.edge_v), r.radiance.cast<double>()});
    lights.world_radiance = setup.environment->radiance(Vec3::UnitZ()).cast<double>();
    lights.camera_background = setup.background.color.cast<double>();
    const std::vector<ExportedSurface> surfaces = {
        {"object", &f.model.mesh, &f.model.mesh.materials, {}}};
    return write_cycles_scene(opt.cmp.out_dir + "/blender", surfaces, lights, f.camera,
                              {f.recipe.max_depth - 2, f.recipe.clamp_indirect});
}

int run(const Options& opt) {
    std::filesystem::remove_all(opt.cmp.out_dir);
    std::filesystem::create_directories(opt.cmp.out_dir);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, opt.threads);
    const OthersLoad others;
    BenchFrame f;
    build_frame(opt, &f);
    std::printf(
        "# bench_single_frame (%s: %s, view %d, %zu area lights, %d×%d, %d threads, max_depth "
        "%d, clamp indirect %g, pixel filter %s%s)\n",
        opt.recipe.c_str(), f.name.c_str(), opt.view, f.frame->setup().rect_lights.size(),
        f.camera.width, f.camera.height, opt.threads, f.recipe.max_depth, f.recipe.clamp_indirect,
        opt.cmp.filter.c_str(), opt.cmp.lambert ? ", Lambert surfaces on both" : "");
    const int status = compare_with_cycles(
        opt.cmp,
        [&](int spp, std::uint64_t seed, const AdaptiveSampling& a) {
            return render_ov9d(opt, f, spp, seed, a);
        },
        [&] { return export_for_blender(opt, f); });
    std::printf("other processes used %.0f%% of the CPUs over the whole benchmark\n",
                others.percent());
    return status;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    using namespace ov9d::bench;
    Options opt;
    CLI::App app(
        "bench_single_frame: a frame of the single-object recipe, ov9d against Cycles "
        "at equal RMSE");
    app.add_option("--recipe", opt.recipe, "single-object recipe")->capture_default_str();
    app.add_option("--objects", opt.objects, "object set")->capture_default_str();
    app.add_option("--object", opt.object, "object name (default: the set's first)");
    app.add_option("--view", opt.view, "view index")->capture_default_str();
    app.add_option("--width", opt.width, "frame width (intrinsics scaled)")->capture_default_str();
    add_comparison_options(app, &opt.cmp);
    CLI11_PARSE(app, argc, argv);
    try {
        return run(opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
