// bench_memory: peak memory and BVH build time for a 1M-triangle object.
//
// A bumpy sphere of ~1M triangles (with per-corner UVs, like a textured scan) is built in
// memory, then its BVH, then one 640×480 frame is rendered (GT passes and RGB at 16 spp) in the
// cycles_frame.py setting. Peak RSS (getrusage ru_maxrss) is read after each step, so the
// mesh's and the BVH's shares are visible. A last step builds the same triangles at Embree's
// medium quality for comparison; it comes after every reported peak.
#include <tbb/global_control.h>

#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "bench_timing.h"
#include "cycles_frame_scene.h"
#include "flat_scene.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/environment.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/lights.h"
#include "ov9d/render/path_tracer.h"
#include "ov9d/render/shape_bvh.h"
#include "synthetic_mesh.h"

namespace ov9d::bench {
namespace {

struct Options {
    int rings = 501;  // 2 · 1000 · 500 = 1,000,000 triangles
    int segments = 1000;
    int threads = 2;
    int spp = 16;
};

double mesh_mib(const Mesh& m) {
    const double bytes = m.positions.size() * sizeof(m.positions[0]) +
                         m.triangles.size() * sizeof(m.triangles[0]) +
                         m.corner_uvs.size() * sizeof(m.corner_uvs[0]) +
                         m.corner_normals.size() * sizeof(m.corner_normals[0]) +
                         m.triangle_materials.size() * sizeof(m.triangle_materials[0]);
    return bytes / (1024.0 * 1024.0);
}

int run(const Options& opt) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, opt.threads);
    std::printf("# bench_memory  (%d threads; load average %.2f)\n", opt.threads,
                load_average_1min());
    Table table({"step", "seconds", "peak RSS MiB", "RSS now MiB"});
    auto row = [&](const std::string& step, double seconds) {
        table.add({step, seconds >= 0 ? fmt(seconds) : "", fmt(peak_rss_mib(), 4),
                   fmt(current_rss_mib(), 4)});
    };

    const OthersLoad others;
    row("process start (libraries loaded)", -1);
    EmbreeDevice device;
    row("Embree device", -1);
    const double start_peak = peak_rss_mib();

    auto t0 = Clock::now();
    const Mesh mesh = bumpy_sphere(opt.rings, opt.segments, 100.0);
    const double mesh_s = seconds_since(t0);
    row("mesh in memory", mesh_s);
    const double mesh_peak = peak_rss_mib();

    t0 = Clock::now();
    const ShapeBvh shape(device, mesh);
    const double bvh_s = seconds_since(t0);
    row("ShapeBvh (Embree, build quality high)", bvh_s);
    const double bvh_peak = peak_rss_mib();

    const Vec3 size = shape.bbox_max() - shape.bbox_min();
    const CyclesFrame frame = cycles_frame(Mat3::Identity(), size);
    const Camera cam = blender_camera();
    t0 = Clock::now();
    const FrameScene scene(device, {RenderInstance{&shape, frame.cam_from_model}}, {frame.light});
    const Environment env(frame.world_radiance);
    const LightSet lights(scene, {}, env);
    row("FrameScene + LightSet", seconds_since(t0));

    t0 = Clock::now();
    const GtImages gt = render_gt(scene, cam);
    const double gt_s = seconds_since(t0);
    row("render_gt", gt_s);

    RenderSettings settings;
    settings.spp = opt.spp;
    settings.max_depth = 6;
    t0 = Clock::now();
    const RgbImage rgb = render_rgb(scene, cam, lights, env, Background{}, settings);
    const double rgb_s = seconds_since(t0);
    row("render_rgb " + std::to_string(opt.spp) + " spp", rgb_s);
    const double frame_peak = peak_rss_mib();

    t0 = Clock::now();
    { const FlatScene medium(device, mesh, RigidTransform::identity(), RTC_BUILD_QUALITY_MEDIUM); }
    const double medium_s = seconds_since(t0);
    row("(same triangles, build quality medium)", medium_s);

    std::printf("%zu triangles, %zu vertices; mesh arrays %.1f MiB; %d of %d pixels hit\n",
                mesh.triangles.size(), mesh.positions.size(), mesh_mib(mesh),
                gt.objects.at(0).px_count_visib, cam.width * cam.height);
    table.print();
    std::printf(
        "mesh share of the peak: %.1f MiB, BVH share: %.1f MiB (%.0f B/triangle), "
        "rendering: %.1f MiB\n",
        mesh_peak - start_peak, bvh_peak - mesh_peak,
        (bvh_peak - mesh_peak) * 1024.0 * 1024.0 / double(mesh.triangles.size()),
        frame_peak - bvh_peak);
    print_bench_line("memory", {{"triangles", std::to_string(mesh.triangles.size())},
                                {"start_peak_mib", fmt(start_peak, 4)},
                                {"mesh_peak_mib", fmt(mesh_peak, 4)},
                                {"bvh_peak_mib", fmt(bvh_peak, 4)},
                                {"frame_peak_mib", fmt(frame_peak, 4)},
                                {"bvh_build_s", fmt(bvh_s, 4)},
                                {"bvh_build_medium_s", fmt(medium_s, 4)},
                                {"gt_s", fmt(gt_s, 4)},
                                {"rgb_s", fmt(rgb_s, 4)},
                                {"spp", std::to_string(opt.spp)},
                                {"others_pct", fmt(others.percent(), 2)}});
    return rgb.linear.empty() ? 1 : 0;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    using namespace ov9d::bench;
    Options opt;
    CLI::App app("bench_memory: peak RSS and BVH build time of a 1M-triangle object");
    app.add_option("--rings", opt.rings, "latitude bands (triangles = 2·segments·(rings − 1))");
    app.add_option("--segments", opt.segments, "longitude steps");
    app.add_option("--threads", opt.threads, "threads");
    app.add_option("--spp", opt.spp, "RGB samples per pixel");
    CLI11_PARSE(app, argc, argv);
    try {
        return run(opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
