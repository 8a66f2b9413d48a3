// `ov9d render frame`: one object, one view, one frame of a dataset — the quickest way to see what
// a mesh renders like and to check a dataset's conventions end to end.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "ov9d/core/camera.h"
#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset_writer.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/preview.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/mesh/bop_ply.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/render/shape_bvh.h"
#include "ov9d/scene/look_at.h"

namespace ov9d::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Left in the output folder before anything else, so that a second run (also after a killed
// one) knows the folder is a frame output it may overwrite, and any other folder is refused.
constexpr const char* kFrameMarker = ".ov9d-render-frame";
constexpr double kDepthScale = 0.1;  // mm per depth PNG unit, BOP's and OO3D-9D's choice
constexpr int kObjId = 1;
// Constant environment radiance: a grey sky that fills the shadows the top light leaves.
constexpr float kEnvironmentRadiance = 0.3f;

struct FrameOptions {
    std::string object;
    std::string unit;          // empty: not given
    double scale_to_mm = 0.0;  // 0: not given
    std::string out;
    std::string name;      // empty: the mesh file's stem
    std::string category;  // empty: the name without its trailing _NNN
    int spp = 64;
    std::uint64_t seed = 0;
    double distance = 4.0;  // in bbox diagonals, from the object's centre
    double azimuth_deg = 30.0;
    double elevation_deg = 25.0;
    int width = 0, height = 0;  // 0: YCB-V's 640×480
    std::string rgb = "png";
    int max_depth = 4;
    bool force = false;
};

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

void stage(const char* name, double seconds, const std::string& detail = "") {
    char line[64];
    std::snprintf(line, sizeof line, "render frame: %-5s %7.3f s", name, seconds);
    log_line(std::string(line) + (detail.empty() ? "" : "  " + detail));
}

// Every check that needs no file, before anything is read or written.
void validate(const FrameOptions& opt) {
    if (opt.spp < 1) throw Error("--spp", "must be at least 1, not " + std::to_string(opt.spp));
    if (opt.max_depth < 1)
        throw Error("--max-depth", "must be at least 1, not " + std::to_string(opt.max_depth));
    if (!(opt.distance > 0) || !std::isfinite(opt.distance))
        throw Error("--distance", "must be a positive number of bbox diagonals");
    if (!std::isfinite(opt.azimuth_deg)) throw Error("--azimuth", "must be a finite angle");
    if (!(std::abs(opt.elevation_deg) <= 90))
        throw Error("--elevation", "must be within [-90, 90] degrees");
    if ((opt.width != 0 || opt.height != 0) && (opt.width < 1 || opt.height < 1))
        throw Error("--width/--height", "must both be positive");
    if (!opt.unit.empty()) {
        try {
            unit_scale_to_mm(opt.unit);
        } catch (const Error& e) {
            throw Error("--unit", e.reason());
        }
    }
    if (opt.scale_to_mm != 0 && (!(opt.scale_to_mm > 0) || !std::isfinite(opt.scale_to_mm)))
        throw Error("--scale-to-mm", "must be a positive number");
    try {
        parse_rgb_format(opt.rgb);
    } catch (const Error& e) {
        throw Error("--rgb", e.reason());
    }
}

// OmniObject3D names objects <category>_<NNN>: the category is the name without the number.
std::string category_of(const std::string& name) {
    const auto underscore = name.rfind('_');
    if (underscore == std::string::npos || underscore == 0 || underscore + 1 == name.size())
        return name;
    for (size_t i = underscore + 1; i < name.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(name[i]))) return name;
    return name.substr(0, underscore);
}

// The mesh file's stem as a dataset name: lower case, spaces as '_'.
std::string object_name(const std::string& mesh_path) {
    std::string name = fs::path(mesh_path).stem().string();
    for (char& c : name) c = c == ' ' ? '_' : char(std::tolower(static_cast<unsigned char>(c)));
    return name.empty() ? "object" : name;
}

// Refuses a folder we did not make, unless forced: a typo in --out must not scatter files
// into someone's data. A frame output of another object is refused too, since its scene
// folder would stay behind next to ours.
void check_output_folder(const fs::path& dir, const std::string& scene, bool force) {
    std::error_code ec;
    if (!fs::exists(dir, ec)) return;
    if (!fs::is_directory(dir, ec)) throw Error(dir.string(), "exists and is not a folder");
    if (force || fs::is_empty(dir, ec)) return;
    if (!fs::exists(dir / kFrameMarker, ec))
        throw Error(dir.string(),
                    "is not empty and is not an ov9d render frame output; choose another --out "
                    "or pass --force");
    if (!fs::is_directory(dir / "train", ec)) return;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir / "train", ec)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_directory() && name != scene && name[0] != '.')
            throw Error(dir.string(), "holds the frame of another object (train/" + name +
                                          "); choose another --out or pass --force");
    }
}

void make_folder(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir.string(), "cannot create the folder: " + ec.message());
}

// YCB-V's intrinsics, scaled to another image size so the field of view stays the same.
Camera frame_camera(int width, int height) {
    Camera cam = ycbv_camera();
    if (width > 0) {
        const double sx = double(width) / cam.width, sy = double(height) / cam.height;
        cam.K.row(0) *= sx;
        cam.K.row(1) *= sy;
        cam.width = width;
        cam.height = height;
    }
    return cam;
}

// A square light of side = diag, 3·diag above the object centre (world +y), facing down.
// Radiance: a small source of area A at height h gives E ≈ L·A/h² = L/9 on a face looking
// up, and the grey environment gives E = π·L_env. A white Lambertian face reflects E/π, so
// L = 9π(1 − L_env) makes rect + environment sum to about 1 (the square's exact form factor is
// 3.6 % below the small-source value, close enough for "reasonably exposed").
RectLight top_light(double diag_mm, const RigidTransform& cam_from_world) {
    const Vec3 corner_world(-diag_mm / 2, 3 * diag_mm, -diag_mm / 2);
    // x × z = −y: the emitting side faces down, towards the object.
    const Vec3 edge_u_world = diag_mm * Vec3::UnitX(), edge_v_world = diag_mm * Vec3::UnitZ();
    RectLight light;
    light.corner = cam_from_world * corner_world;
    light.edge_u = cam_from_world.rotate(edge_u_world);
    light.edge_v = cam_from_world.rotate(edge_v_world);
    const float radiance = float(9 * M_PI * (1 - kEnvironmentRadiance));
    light.radiance = Rgb::Constant(radiance);
    return light;
}

// The library's resumable dataset writer with one frame: the layout `render single` writes.
void write_one_frame_dataset(const DatasetLayout& layout, const std::string& scene,
                             const Model& model, const std::string& mesh, const Camera& camera,
                             const FrameImages& images) {
    const ObjectInfo& info = model.info;
    const DepthImage depth =
        depth_mm_to_png(images.depth_mm, images.width, images.height, kDepthScale);
    const std::string depth_path = layout.image_path("train", scene, "depth", 0, ".png");
    if (std::count(depth.pixels.begin(), depth.pixels.end(), 65535))
        warn(depth_path, "depths beyond 6553.5 mm are clamped; lower --distance");
    const FrameImageFiles files = frame_image_files(images, depth);
    FrameRecord record;
    record.camera.K = camera.K;
    record.camera.depth_scale = kDepthScale;
    record.camera.cam_from_world = camera.cam_from_world;
    for (const ObjectImages& object : images.objects) {
        SceneGtInstance gt;
        gt.obj_id = kObjId;
        gt.cam_from_model = camera.cam_from_world;  // world = model frame
        record.gt.push_back(gt);
        record.gt_info.push_back(object.gt_info);
        record.meta.push_back(scene_meta_instance(info));
    }
    write_frame(layout, "train", scene, 0, files, record);
    write_scene_files(layout, "train", scene);

    make_folder(fs::path(layout.root) / "models");
    write_bop_ply(model, layout.model_path(kObjId));
    write_object_record(layout, info,
                        {{"name", info.name},
                         {"category", info.category},
                         {"mesh", mesh},
                         {"symmetry_class", symmetry_class_name(info.symmetry_class())}});
    CameraJson camera_json;
    camera_json.fx = camera.fx();
    camera_json.fy = camera.fy();
    camera_json.cx = camera.cx();
    camera_json.cy = camera.cy();
    camera_json.width = camera.width;
    camera_json.height = camera.height;
    camera_json.depth_scale = kDepthScale;
    write_dataset_root_files(layout, camera_json, {info.category});
}

int render_frame_command(const FrameOptions& opt) {
    const auto start_all = Clock::now();
    validate(opt);
    const UnitRequest unit = opt.scale_to_mm > 0 ? UnitRequest{opt.scale_to_mm, "--scale-to-mm"}
                             : opt.unit.empty()
                                 ? UnitRequest{}
                                 : UnitRequest{unit_scale_to_mm(opt.unit), "--unit " + opt.unit};
    const std::string name = opt.name.empty() ? object_name(opt.object) : opt.name;
    DatasetLayout layout;
    layout.root = opt.out;
    layout.rgb_ext = rgb_extension(parse_rgb_format(opt.rgb));
    const std::string scene = name + "_000";
    const fs::path root = opt.out;
    check_output_folder(root, scene, opt.force);

    auto start = Clock::now();
    Model model = load_model(opt.object, unit);
    model.info.obj_id = kObjId;
    model.info.name = name;
    model.info.category = opt.category.empty() ? category_of(name) : opt.category;
    const double diag = model.info.diagonal_mm();
    if (!(diag > 0)) throw Error(opt.object, "has a degenerate (zero-size) bounding box");
    char detail[160];
    std::snprintf(detail, sizeof detail, "%s: %zu vertices, %zu triangles, %.1f × %.1f × %.1f mm",
                  name.c_str(), model.mesh.positions.size(), model.mesh.triangles.size(),
                  model.info.bbox_size_mm.x(), model.info.bbox_size_mm.y(),
                  model.info.bbox_size_mm.z());
    stage("load", seconds_since(start), detail);

    start = Clock::now();
    EmbreeDevice device;
    const ShapeBvh shape(device, model.mesh);
    stage("bvh", seconds_since(start));

    // World = model frame, y up: the camera sits on a sphere of radius distance·diag around the
    // object's centre, looking at it.
    Camera camera = frame_camera(opt.width, opt.height);
    const Vec3 up_world = Vec3::UnitY();
    const Vec3 eye_world =
        opt.distance * diag *
        direction_from_azimuth_elevation(opt.azimuth_deg, opt.elevation_deg, up_world);
    camera.cam_from_world = cam_from_world_look_at(eye_world, Vec3::Zero(), up_world);

    const Environment environment(Rgb::Constant(kEnvironmentRadiance));
    FrameSetup setup;
    setup.instances = {{&shape, camera.cam_from_world, false}};
    setup.rect_lights = {top_light(diag, camera.cam_from_world)};
    setup.environment = &environment;
    setup.background.kind = Background::Kind::Environment;
    RenderSettings settings;
    settings.spp = opt.spp;
    settings.max_depth = opt.max_depth;
    settings.seed = opt.seed;
    settings.frame_key = 0;

    const FrameImages images = render_frame(device, setup, camera, settings);
    stage("gt", images.timings.scene_s + images.timings.gt_s);
    char rgb_detail[64];
    std::snprintf(rgb_detail, sizeof rgb_detail, "%d×%d, %d spp", camera.width, camera.height,
                  opt.spp);
    stage("rgb", images.timings.rgb_s, rgb_detail);

    start = Clock::now();
    make_folder(root);
    write_file_atomic((root / kFrameMarker).string(), "{\"command\": \"render frame\"}\n");
    write_one_frame_dataset(layout, scene, model, opt.object, camera, images);
    PreviewInputs preview;
    preview.rgb = &images.rgb8;
    preview.depth_mm = &images.depth_mm;
    preview.nocs = &images.nocs;
    for (const ObjectImages& object : images.objects)
        preview.masks_visib.push_back(&object.mask_visib);
    write_preview_png((root / "preview.png").string(), preview);
    stage("write", seconds_since(start));

    const SceneGtInfo& gt_info = images.objects.at(0).gt_info;
    std::printf("%s: %d×%d, %d spp, %d object pixels (visib_fract %.3f) -> %s in %.2f s\n",
                name.c_str(), camera.width, camera.height, opt.spp, gt_info.px_count_visib,
                gt_info.visib_fract, root.string().c_str(), seconds_since(start_all));
    return 0;
}

}  // namespace

void add_render_command(CLI::App& app, Action* action) {
    CLI::App* render = app.add_subcommand(
        "render",
        "Render datasets (BOP layout with NOCS maps). Subcommands: single (many views of each "
        "object of a set, OO3D-9D's single-object data), frame (one object, one view).");
    render->require_subcommand(1);

    auto opt = std::make_shared<FrameOptions>();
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
    frame->add_option("--object", opt->object, "mesh file (OBJ, PLY, STL, glTF/GLB, ...)")
        ->required();
    frame->add_option("--out", opt->out, "output folder (refused if it holds anything else)")
        ->required();
    CLI::Option* unit = frame->add_option(
        "--unit", opt->unit,
        "unit of the mesh: mm, cm or m (default: the unit the file declares, else mm)");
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
}

}  // namespace ov9d::cli
