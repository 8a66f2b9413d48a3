// `ov9d render frame`: one object, one view, one frame of a dataset (generate/frame_dataset.h).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "ov9d/core/log.h"
#include "ov9d/generate/frame_dataset.h"

namespace ov9d::cli {
namespace {

void stage(const char* name, double seconds, const std::string& detail = "") {
    char line[64];
    std::snprintf(line, sizeof line, "render frame: %-5s %7.3f s", name, seconds);
    log_line(std::string(line) + (detail.empty() ? "" : "  " + detail));
}

int render_frame_command(const FrameDatasetJob& job) {
    const FrameDatasetReport r = render_frame_dataset(job);
    char detail[256];
    std::snprintf(detail, sizeof detail, "%s: %d vertices, %d triangles, %.1f × %.1f × %.1f mm, %s",
                  r.name.c_str(), r.vertices, r.triangles, r.size_mm.x(), r.size_mm.y(),
                  r.size_mm.z(), r.unit.c_str());
    stage("load", r.load_s, detail);
    stage("bvh", r.bvh_s);
    stage("gt", r.gt_s);
    char rgb_detail[128];
    std::snprintf(rgb_detail, sizeof rgb_detail, "%d×%d, %d spp, %lld samples dropped (NaN/Inf)",
                  r.width, r.height, job.spp, static_cast<long long>(r.dropped_samples));
    stage("rgb", r.rgb_s, rgb_detail);
    char write_detail[96] = "";
    if (r.depth_scale != 0.1)
        std::snprintf(write_detail, sizeof write_detail,
                      "depth_scale %g mm (0.1 would clamp the farthest depth)", r.depth_scale);
    stage("write", r.write_s, write_detail);
    std::printf("%s: %d×%d, %d spp, %d object pixels (visib_fract %.3f) -> %s in %.2f s\n",
                r.name.c_str(), r.width, r.height, job.spp, r.gt_info.px_count_visib,
                r.gt_info.visib_fract, job.out.c_str(), r.wall_s);
    return 0;
}

}  // namespace

void add_render_command(CLI::App& app, Action* action) {
    CLI::App* render = app.add_subcommand(
        "render",
        "Render datasets (BOP layout with NOCS maps). Subcommands: single (many views of each "
        "object of a set, OO3D-9D's single-object data), multi (objects settled in a room, "
        "OO3D-9D's multi-object data), frame (one object, one view).");
    render->require_subcommand(1);

    auto opt = std::make_shared<FrameDatasetJob>();
    CLI::App* frame = render->add_subcommand(
        "frame", "Render one view of one mesh into a one-frame dataset (BOP layout with NOCS).");
    frame->footer(
        "\nWrites camera.json, objects.json, class_list.json, models/, "
        "models_info_with_symmetry.json, train/<name>_000/ (rgb, depth, nocs, mask, mask_visib, "
        "scene_camera/gt/gt_info/meta.json) and preview.png.\n"
        "The object stands at the world origin in its model frame (y up); the camera, with "
        "YCB-V's intrinsics (scaled to --width/--height), looks at it from distance × bbox "
        "diagonal. One square light of side = diagonal hangs 3 diagonals above it (+y), in a grey "
        "sky of radiance 0.3.\n\n"
        "Examples:\n"
        "  ov9d render frame --object tests/data/meshes/fuze.obj --unit m --out /tmp/fuze "
        "--spp 16\n"
        "  ov9d render frame --object tests/data/meshes/Duck.glb --scale-to-mm 100 --out "
        "/tmp/duck --azimuth 120 --elevation 40 --rgb jpg\n"
        "  ov9d render frame --object tests/data/meshes/bunny.ply --unit m --out /tmp/bunny "
        "--width 320 --height 240 --spp 256 --seed 3");
    frame->add_option("--object", opt->mesh, "mesh file (OBJ, PLY, STL, glTF/GLB, ...)")
        ->required();
    frame->add_option("--out", opt->out, "output folder (refused if it holds anything else)")
        ->required();
    CLI::Option* unit =
        frame->add_option("--unit", opt->unit,
                          "unit of the mesh: mm, cm or m (default: the unit the file declares, "
                          "else mm)");
    frame->add_option("--scale-to-mm", opt->scale_to_mm, "millimetres per mesh unit")
        ->excludes(unit);
    frame->add_option("--name", opt->name, "object name (default: the mesh file's stem)");
    frame->add_option("--category", opt->category,
                      "category (default: the name without a trailing _NNN)");
    frame->add_option("--spp", opt->spp, "samples per pixel")->capture_default_str();
    frame->add_option("--seed", opt->seed, "random seed (same seed, same bytes)")
        ->capture_default_str();
    frame->add_option("--distance", opt->distance, "camera distance in bbox diagonals")
        ->capture_default_str();
    frame->add_option("--azimuth", opt->azimuth_deg, "degrees about +y, 0 = from +x")
        ->capture_default_str();
    frame->add_option("--elevation", opt->elevation_deg, "degrees above the xz plane")
        ->capture_default_str();
    CLI::Option* width =
        frame->add_option("--width", opt->width, "image width (default 640, K scaled)");
    CLI::Option* height =
        frame->add_option("--height", opt->height, "image height (default 480, K scaled)");
    width->needs(height);
    height->needs(width);
    frame->add_option("--rgb", opt->rgb, "RGB format: png or jpg (quality 95)")
        ->capture_default_str();
    frame->add_option("--max-depth", opt->max_depth, "surface interactions per path")
        ->capture_default_str();
    frame->add_flag("--force", opt->force, "write into a folder that is not a frame output");
    frame->callback([opt, action] { *action = [opt] { return render_frame_command(*opt); }; });
    add_render_single_command(*render, action);
    add_render_multi_command(*render, action);
}

}  // namespace ov9d::cli
