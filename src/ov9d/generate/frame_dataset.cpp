#include "ov9d/generate/frame_dataset.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "ov9d/core/camera.h"
#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/core/stopwatch.h"
#include "ov9d/generate/dataset_session.h"
#include "ov9d/generate/studio_lighting.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/preview.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/shape_bvh.h"
#include "ov9d/scene/look_at.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

constexpr double kDepthScale = 0.1;  // mm per depth PNG unit, BOP's and OO3D-9D's choice
constexpr int kObjId = 1;
// What an earlier ov9d left in a frame output before the dataset session's run.json.
constexpr const char* kLegacyFrameMarker = ".ov9d-render-frame";

const Json& identity() {
    static const Json id = {{"command", "render frame"}};
    return id;
}

// Every check that needs no file, before anything is read or written.
void validate(const FrameDatasetJob& job) {
    if (job.spp < 1) throw Error("--spp", "must be at least 1, not " + std::to_string(job.spp));
    if (job.max_depth < 1)
        throw Error("--max-depth", "must be at least 1, not " + std::to_string(job.max_depth));
    if (!(job.distance > 0) || !std::isfinite(job.distance))
        throw Error("--distance", "must be a positive number of bbox diagonals");
    if (!std::isfinite(job.azimuth_deg)) throw Error("--azimuth", "must be a finite angle");
    if (!(std::abs(job.elevation_deg) <= 90))
        throw Error("--elevation", "must be within [-90, 90] degrees");
    if ((job.width != 0 || job.height != 0) && (job.width < 1 || job.height < 1))
        throw Error("--width/--height", "must both be positive");
    if (!job.unit.empty()) {
        try {
            unit_scale_to_mm(job.unit);
        } catch (const Error& e) {
            throw Error("--unit", e.reason());
        }
    }
    if (job.scale_to_mm != 0 && (!(job.scale_to_mm > 0) || !std::isfinite(job.scale_to_mm)))
        throw Error("--scale-to-mm", "must be a positive number");
    try {
        parse_rgb_format(job.rgb);
    } catch (const Error& e) {
        throw Error("--rgb", e.reason());
    }
}

// The mesh file's stem as a dataset name: lower case, spaces as '_'.
std::string object_name(const std::string& mesh_path) {
    std::string name = fs::path(mesh_path).stem().string();
    for (char& c : name) c = c == ' ' ? '_' : char(std::tolower(static_cast<unsigned char>(c)));
    return name.empty() ? "object" : name;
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

Json objects_entry(const FrameDatasetJob& job, const ObjectInfo& info) {
    return {{"name", info.name},
            {"category", info.category},
            {"mesh", job.mesh},
            {"symmetry_class", symmetry_class_name(info.symmetry_class())}};
}

// A frame output of another object is refused: its scene folder would stay behind next to ours.
void check_same_object(const DatasetLayout& layout, const std::string& name, bool force) {
    if (force) return;
    const Json previous = read_object_record(layout, kObjId);
    if (previous.is_null() || !previous.contains("name") || previous["name"] == name) return;
    const std::string other = previous["name"].is_string() ? previous["name"].get<std::string>()
                                                           : previous["name"].dump();
    throw Error(layout.root, "holds the frame of another object (train/" + other +
                                 "_000); choose another --out or pass --force");
}

// An output of an earlier ov9d, marked by a file instead of run.json, is a render frame output.
void adopt_legacy_output(const DatasetLayout& layout) {
    const fs::path marker = fs::path(layout.root) / kLegacyFrameMarker;
    std::error_code ec;
    if (!fs::exists(marker, ec) || fs::exists(fs::path(layout.state_dir()) / "run.json", ec))
        return;
    make_folders(layout.state_dir());
    write_file_atomic((fs::path(layout.state_dir()) / "run.json").string(),
                      dump_python_json(identity()) + "\n");
    fs::remove(marker, ec);
}

void write_frame_preview(const std::string& path, const FrameImages& images) {
    PreviewInputs preview;
    preview.rgb = &images.rgb8;
    preview.depth_mm = &images.depth_mm;
    preview.nocs = &images.nocs;
    for (const ObjectImages& object : images.objects)
        preview.masks_visib.push_back(&object.mask_visib);
    write_preview_png(path, preview);
}

Model load_frame_object(const FrameDatasetJob& job, const std::string& name) {
    const UnitRequest unit = job.scale_to_mm > 0 ? UnitRequest{job.scale_to_mm, "--scale-to-mm"}
                             : job.unit.empty()
                                 ? UnitRequest{}
                                 : UnitRequest{unit_scale_to_mm(job.unit), "--unit " + job.unit};
    Model model = load_model(job.mesh, unit);
    model.info.obj_id = kObjId;
    model.info.name = name;
    model.info.category = job.category.empty() ? category_of_object_name(name) : job.category;
    if (!(model.info.diagonal_mm() > 0))
        throw Error(job.mesh, "has a degenerate (zero-size) bounding box");
    return model;
}

// World = model frame, y up: the camera on a sphere of radius distance · diagonal around the
// object's centre, looking at it.
Camera place_camera(const FrameDatasetJob& job, double diagonal_mm) {
    Camera camera = frame_camera(job.width, job.height);
    const Vec3 up_world = Vec3::UnitY();
    const Vec3 eye_world =
        job.distance * diagonal_mm *
        direction_from_azimuth_elevation(job.azimuth_deg, job.elevation_deg, up_world);
    camera.cam_from_world = cam_from_world_look_at(eye_world, Vec3::Zero(), up_world);
    return camera;
}

// Through the dataset session: the model, the frame, its scene, the root files; then the preview.
// Returns the frame's depth_scale.
double write_frame_dataset(const DatasetLayout& layout, const FrameDatasetJob& job,
                           const Model& model, const Camera& camera, const FrameImages& images) {
    adopt_legacy_output(layout);
    check_same_object(layout, model.info.name, job.force);
    const std::string scene = model.info.name + "_000";
    DatasetSession session(layout, identity(), job.force);
    session.register_object(model, objects_entry(job, model.info), "train", {scene});
    const double depth_scale = session.write_frame({"train", scene, 0}, images, camera, kDepthScale,
                                                   {{&model.info, camera.cam_from_world}});
    session.write_scene("train", scene);
    session.write_root_files(camera_json_of(camera, kDepthScale), {model.info.category});
    write_frame_preview((fs::path(layout.root) / "preview.png").string(), images);
    return depth_scale;
}

}  // namespace

FrameDatasetReport render_frame_dataset(const FrameDatasetJob& job) {
    const auto start_all = SteadyClock::now();
    validate(job);
    FrameDatasetReport report;
    report.name = job.name.empty() ? object_name(job.mesh) : job.name;
    DatasetLayout layout;
    layout.root = job.out;
    layout.rgb_ext = rgb_extension(parse_rgb_format(job.rgb));
    if (!fs::exists(fs::path(layout.root) / kLegacyFrameMarker)) {
        DatasetSession::check(layout, identity(), job.force);
        check_same_object(layout, report.name, job.force);
    }

    auto start = SteadyClock::now();
    const Model model = load_frame_object(job, report.name);
    report.vertices = int(model.mesh.positions.size());
    report.triangles = int(model.mesh.triangles.size());
    report.size_mm = model.info.bbox_size_mm;
    report.unit = model.unit.description();
    report.load_s = seconds_since(start);

    start = SteadyClock::now();
    EmbreeDevice device;
    const ShapeBvh shape(device, model.mesh);
    report.bvh_s = seconds_since(start);

    const Camera camera = place_camera(job, model.info.diagonal_mm());
    const Environment environment(Rgb::Constant(kStudioSkyRadiance));
    FrameSetup setup;
    setup.instances = {{&shape, camera.cam_from_world, false}};
    setup.rect_lights = {
        studio_top_light(Vec3::Zero(), model.info.diagonal_mm(), camera.cam_from_world)};
    setup.environment = &environment;
    setup.background.kind = Background::Kind::Environment;
    RenderSettings settings;
    settings.spp = job.spp;
    settings.max_depth = job.max_depth;
    settings.seed = job.seed;
    settings.frame_key = 0;
    const FrameImages images = render_frame(device, setup, camera, settings);
    report.gt_s = images.timings.scene_s + images.timings.gt_s;
    report.rgb_s = images.timings.rgb_s;
    report.width = camera.width;
    report.height = camera.height;
    report.gt_info = images.objects.at(0).gt_info;
    report.dropped_samples = images.dropped_samples;

    start = SteadyClock::now();
    report.depth_scale = write_frame_dataset(layout, job, model, camera, images);
    report.write_s = seconds_since(start);
    report.wall_s = seconds_since(start_all);
    return report;
}

}  // namespace ov9d
