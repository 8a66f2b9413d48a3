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
#include "ov9d/generate/capture_camera.h"
#include "ov9d/generate/object_library.h"
#include "ov9d/generate/room.h"
#include "ov9d/generate/scene_physics.h"
#include "ov9d/generate/settled_scene.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/scene/multi_recipe.h"
#include "recipe_frame_bench.h"
#include "srgb8_image.h"

namespace ov9d::bench {
namespace {

struct Options {
    std::string recipe = OV9D_SOURCE_DIR "/scenes/oo3d9d_multi.json";
    std::string objects = OV9D_SOURCE_DIR "/examples/objects";
    int scene = 0;
    int width = 320;
    int threads = 2;
    RecipeFrameComparison cmp;
    Options() {
        cmp.bench_name = "multi_frame_equal_quality";
        cmp.adaptive_bench_name = "multi_frame_adaptive_equal_quality";
        cmp.out_dir = "/tmp/ov9d_bench_multi_frame";
    }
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
    if (opt.cmp.lambert)  // the room and the ceiling panel have no specular lobe already
        for (PlacedObject& o : s->settling.objects)
            for (Material& m : o.materials) m.specular_weight = 0;
    s->room = room_mesh(s->recipe.room, room_texture(s->draw.room_texture, {}));
    s->ceiling = ceiling_light_mesh(s->recipe.lights.ceiling, s->draw.ceiling.radiance());
    s->settled.emplace(s->device, s->recipe, s->draw, s->settling.objects,
                       room_texture(s->draw.room_texture, {}));
    s->camera = scaled_to_width(
        accepted_capture_camera(s->device, s->recipe, *s->settled, s->recipe.seed, opt.scene, 0),
        opt.width);
}

Ov9dRun render_ov9d(const Options& opt, const BenchScene& s, int spp, std::uint64_t seed,
                    const AdaptiveSampling& adaptive) {
    RenderSettings settings;
    settings.spp = spp;
    settings.filter = cycles_matched_filter(opt.cmp.filter, "--filter");
    settings.max_depth = s.recipe.max_depth;
    settings.clamp_indirect = float(s.recipe.clamp_indirect);
    settings.seed = seed;
    settings.adaptive = adaptive;
    settings.lights_visible_to_camera = true;
    const FrameImages images =
        render_frame(s.device, s.settled->frame_setup(s.camera.cam_from_world), s.camera, settings);
    return {images.timings.rgb_s, to_srgb8(images.rgb_linear), images.rgb_linear.samples_per_pixel};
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
    ExportedLights lights;
    lights.point = ExportedPointLight{s.draw.point_light.position_world, s.draw.point_light.color,
                                      s.recipe.lights.point.power_w};
    return write_cycles_scene(opt.cmp.out_dir + "/blender", surfaces, lights, s.camera,
                              {s.recipe.max_depth - 2, s.recipe.clamp_indirect});
}

int run(const Options& opt) {
    std::filesystem::remove_all(opt.cmp.out_dir);
    std::filesystem::create_directories(opt.cmp.out_dir);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, opt.threads);
    const OthersLoad others;
    BenchScene s;
    build_scene(opt, &s);
    std::printf(
        "# bench_multi_frame (%s scene %d: %zu objects settled, %d×%d, %d threads, max_depth %d, "
        "clamp indirect %g, pixel filter %s%s)\n",
        opt.recipe.c_str(), opt.scene, s.settling.objects.size(), s.camera.width, s.camera.height,
        opt.threads, s.recipe.max_depth, s.recipe.clamp_indirect, opt.cmp.filter.c_str(),
        opt.cmp.lambert ? ", Lambert surfaces on both" : "");
    const int status = compare_with_cycles(
        opt.cmp,
        [&](int spp, std::uint64_t seed, const AdaptiveSampling& a) {
            return render_ov9d(opt, s, spp, seed, a);
        },
        [&] { return export_for_blender(opt, s); });
    std::printf("other processes used %.0f%% of the CPUs over the whole benchmark\n",
                others.percent());
    return status;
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
    add_comparison_options(app, &opt.cmp);
    CLI11_PARSE(app, argc, argv);
    try {
        return run(opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
