// bench_gt: how fast the GT passes (render_gt) run, against the Embree ceiling on the same rays.
//
// For each mesh, one 640×480 single-object frame (YCB-V intrinsics, camera at 4× the bbox
// diagonal as in cycles_frame.py). Measured at 2 threads and at 1:
//   - render_gt: frames/s and primary rays/s (W·H per frame; the amodal rays come on top);
//   - the ceiling: a bare loop of closest-hit rays through the same pixel centres on the same
//     FrameScene, rtcIntersect1 and 8- / 16-wide packets;
//   - for reference, the same loop on a flat scene (no instance, no scene flags), and on the
//     pixels of the object's projected bounding box only (what a culling GT pass would trace).
// The ratio GT ÷ ceiling is the share of Embree's raw speed the GT pass keeps.
#include <tbb/global_control.h>

#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench_timing.h"
#include "cycles_frame_scene.h"
#include "flat_scene.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/shape_bvh.h"
#include "ray_ceiling.h"

namespace ov9d::bench {
namespace {

struct MeshCase {
    std::string name, path;
    double scale_to_mm;
};

struct Options {
    std::string data_dir = OV9D_SOURCE_DIR "/tests/data/meshes";
    double min_seconds = 2.0;
    std::vector<int> threads{2, 1};
    bool gt_only = false;  // no ceilings: for profiling render_gt alone
};

// render_gt's amodal occlusion rays: the pixels of the 3W×3H canvas inside the projected box
// that the visible pass did not already give the object (its bound, recomputed here).
long amodal_ray_count(const GtImages& gt, const RenderInstance& inst, const Camera& cam) {
    const PixelBox box = projected_box(inst.shape->bbox_min(), inst.shape->bbox_max(),
                                       inst.cam_from_model, cam, true);
    return box.area() - gt.objects.at(0).px_count_visib;
}

void bench_mesh(const EmbreeDevice& device, const MeshCase& mc, const Options& opt) {
    const Model model = load_model(opt.data_dir + "/" + mc.path, mc.scale_to_mm);
    const Vec3 size = model.info.bbox_size_mm;
    const CyclesFrame frame = cycles_frame(blender_world_from_model(mc.path), size);
    const Camera cam = ycbv_camera();
    const ShapeBvh shape(device, model.mesh);
    const FrameScene scene(device, {RenderInstance{&shape, frame.cam_from_model, false}});
    const FlatScene flat(device, model.mesh, frame.cam_from_model);
    const FlatScene flat_filter(device, model.mesh, frame.cam_from_model, RTC_BUILD_QUALITY_HIGH,
                                RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    const double rays = double(cam.width) * cam.height;

    const GtImages probe = render_gt(scene, cam);
    const int hits = probe.objects.at(0).px_count_visib;
    const long amodal = amodal_ray_count(probe, scene.instances()[0], cam);
    const PixelBox box =
        projected_box(shape.bbox_min(), shape.bbox_max(), frame.cam_from_model, cam);
    std::printf(
        "\n## %s: %zu triangles, diag %.1f mm, %d of %d pixels hit (%.1f%%), "
        "%ld amodal rays per frame on top of %d primary; projected box %ld pixels\n",
        mc.name.c_str(), model.mesh.triangles.size(), frame.diag_mm, hits, int(rays),
        100.0 * hits / rays, amodal, int(rays), box.area());

    Table table({"threads", "what", "median ms/frame", "frames/s", "Mrays/s (primary)", "GT ÷ this",
                 "others %"});
    std::vector<float> t;
    for (int threads : opt.threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        OthersLoad others;
        const RunTimes gt = time_repeated([&] { render_gt(scene, cam); }, opt.min_seconds);
        const double gt_others = others.percent();
        const double gt_rate = rays / gt.median();
        table.add({std::to_string(threads), "render_gt", fmt(gt.median() * 1e3),
                   fmt(1.0 / gt.median()), fmt(gt_rate / 1e6), "1", fmt(gt_others, 2)});
        print_bench_line("gt", {{"mesh", mc.name},
                                {"threads", std::to_string(threads)},
                                {"ms_per_frame", fmt(gt.median() * 1e3, 4)},
                                {"fps", fmt(1.0 / gt.median(), 4)},
                                {"primary_mrays_s", fmt(gt_rate / 1e6, 4)},
                                {"runs", std::to_string(gt.runs())},
                                {"others_pct", fmt(gt_others, 2)}});

        struct Ceiling {
            const char* label;
            const char* key;
            RTCScene scene;
            PacketWidth width;
            PixelBox box;
        };
        const PixelBox all = PixelBox::image(cam);
        // The ceilings proper (same rays, same scene), then for reference the flat scene, and
        // the rays a pass would trace if it skipped pixels outside the projected box (rays/s
        // still counted per W·H pixels: the frame rate such a pass could reach).
        const Ceiling ceilings[] = {
            {"ceiling rtcIntersect1", "intersect1", scene.scene(), PacketWidth::One, all},
            {"ceiling rtcIntersect8 (4×2)", "intersect8", scene.scene(), PacketWidth::Eight, all},
            {"ceiling rtcIntersect16 (4×4)", "intersect16", scene.scene(), PacketWidth::Sixteen,
             all},
            {"flat scene rtcIntersect1", "flat_intersect1", flat.scene(), PacketWidth::One, all},
            {"flat + context-filter flag, rtcIntersect1", "flat_filterflag_intersect1",
             flat_filter.scene(), PacketWidth::One, all},
            {"flat scene rtcIntersect16", "flat_intersect16", flat.scene(), PacketWidth::Sixteen,
             all},
            {"box only, rtcIntersect1", "box_intersect1", scene.scene(), PacketWidth::One, box},
            {"box only, rtcIntersect16", "box_intersect16", scene.scene(), PacketWidth::Sixteen,
             box},
        };
        for (const Ceiling& c : ceilings) {
            if (opt.gt_only) break;
            others = OthersLoad();
            const RunTimes rt = time_repeated(
                [&] { trace_pixel_centres(c.scene, cam, kSolidMask, c.width, c.box, &t); },
                opt.min_seconds);
            const double rate = rays / rt.median();
            table.add({std::to_string(threads), c.label, fmt(rt.median() * 1e3),
                       fmt(1.0 / rt.median()), fmt(rate / 1e6), fmt(gt_rate / rate),
                       fmt(others.percent(), 2)});
            print_bench_line("gt_ceiling", {{"mesh", mc.name},
                                            {"threads", std::to_string(threads)},
                                            {"kind", c.key},
                                            {"ms_per_frame", fmt(rt.median() * 1e3, 4)},
                                            {"mrays_s", fmt(rate / 1e6, 4)},
                                            {"gt_ratio", fmt(gt_rate / rate, 4)},
                                            {"runs", std::to_string(rt.runs())},
                                            {"others_pct", fmt(others.percent(), 2)}});
        }
    }
    table.print();
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    using namespace ov9d::bench;
    Options opt;
    CLI::App app("bench_gt: render_gt speed against the Embree ceiling on the same rays");
    app.add_option("--data", opt.data_dir, "folder with fuze.obj and bunny.ply");
    app.add_option("--min-seconds", opt.min_seconds, "timed seconds per measurement (median)");
    app.add_option("--threads", opt.threads, "thread counts to measure");
    app.add_flag("--gt-only", opt.gt_only, "time render_gt only (for a profiler)");
    CLI11_PARSE(app, argc, argv);

    try {
        ov9d::EmbreeDevice device;
        const RTCDevice d = device.get();
        std::printf("# bench_gt  (Embree %ld, native ray8 %ld, ray16 %ld; load average %.2f)\n",
                    long(rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_VERSION)),
                    long(rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)),
                    long(rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)),
                    load_average_1min());
        const MeshCase cases[] = {{"fuze", "fuze.obj", 1000.0}, {"bunny", "bunny.ply", 1000.0}};
        for (const MeshCase& mc : cases) bench_mesh(device, mc, opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
