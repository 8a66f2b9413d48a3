#include "ov9d/render/single_dataset.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/core/progress.h"
#include "ov9d/core/rng.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/contact_sheet.h"
#include "ov9d/io/dataset_writer.h"
#include "ov9d/mesh/bop_ply.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/render/asset_folders.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/render/shape_bvh.h"
#include "ov9d/scene/look_at.h"
#include "ov9d/scene/single_view.h"
#include "ov9d/symmetry/annotation_file.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// What makes the frames' bytes: the recipe without its view count (more views extend a run).
Json run_identity(const SingleRecipe& recipe) {
    Json recipe_json = to_json(recipe);
    recipe_json.erase("views");
    return Json{{"command", "render single"}, {"recipe", recipe_json}};
}

std::string differing_keys(const Json& a, const Json& b) {
    std::string keys;
    std::set<std::string> all;
    for (const auto& item : a.items()) all.insert(item.key());
    for (const auto& item : b.items()) all.insert(item.key());
    for (const std::string& k : all)
        if (!a.contains(k) || !b.contains(k) || a[k] != b[k])
            keys += (keys.empty() ? "" : ", ") + k;
    return keys;
}

void remove_tree(const fs::path& path) {
    std::error_code ec;
    fs::remove_all(path, ec);
    if (ec) throw Error(path.string(), "cannot remove: " + ec.message());
}

// True if `root` holds nothing but our bookkeeping folder: a run killed before it recorded its
// recipe (nothing was rendered yet).
bool only_bookkeeping(const fs::path& root) {
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(root, ec))
        if (entry.path().filename() != ".ov9d") return false;
    return !ec;
}

// Refuses a folder another recipe (or something else) made, unless forced; then records ours.
void claim_output_folder(const DatasetLayout& layout, const SingleRecipe& recipe, bool force) {
    const fs::path root = layout.root, state = layout.state_dir();
    const fs::path run_path = state / "run.json";
    const Json identity = run_identity(recipe);
    std::error_code ec;
    if (fs::exists(root, ec)) {
        if (!fs::is_directory(root, ec)) throw Error(root.string(), "exists and is not a folder");
        if (fs::exists(run_path, ec)) {
            const Json previous = read_json(run_path.string());
            if (previous != identity) {
                if (!force) {
                    const std::string what =
                        previous.contains("recipe") && previous["recipe"].is_object()
                            ? "a recipe that differs in: " +
                                  differing_keys(previous["recipe"], identity["recipe"])
                            : "another command";
                    throw Error(root.string(), "was rendered with " + what +
                                                   "; choose another --out, or pass --force to "
                                                   "render every frame again");
                }
                remove_tree(state / "frames");
                remove_tree(state / "objects");
            }
        } else if (!only_bookkeeping(root) && !force) {
            throw Error(root.string(),
                        "is not empty and is not an ov9d render single output; choose another "
                        "--out or pass --force");
        }
    }
    fs::create_directories(state, ec);
    if (ec) throw Error(state.string(), "cannot create the folder: " + ec.message());
    write_file_atomic(run_path.string(), dump_python_json(identity) + "\n");
}

struct ViewSlot {
    int view;
    std::string scene;
    int im_id;
};

std::string scene_name(const std::string& object, int part) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "_%03d", part);
    return object + suffix;
}

// A square of side 20 diagonals under the object, touching its bbox from below.
Mesh ground_plane(const ObjectInfo& info, const Vec3& up, const Vec3& albedo) {
    const Vec3 half = info.bbox_size_mm / 2;
    const double below = half.cwiseProduct(up.cwiseAbs()).sum();
    const RigidTransform basis = cam_from_world_look_at(Vec3::Zero(), -up, up.unitOrthogonal());
    const Vec3 x = basis.R.row(0).transpose(), y = basis.R.row(1).transpose();
    const double s = 10 * info.diagonal_mm();
    const Vec3 c = -below * up;
    Mesh mesh;
    mesh.source = "ground plane";
    const std::array<Vec3, 4> corners = {c - s * x - s * y, c + s * x - s * y, c + s * x + s * y,
                                         c - s * x + s * y};
    for (const Vec3& p : corners) mesh.positions.push_back(p.cast<float>());
    // Wound so the geometric normal is +up (the renderer shades both sides anyway).
    mesh.triangles = {{0, 2, 1}, {0, 3, 2}};
    if ((x.cross(y)).dot(up) < 0) mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.triangle_materials = {0, 0};
    Material m;
    m.name = "ground";
    m.base_color_factor =
        Eigen::Vector4f(float(albedo.x()), float(albedo.y()), float(albedo.z()), 1);
    m.specular_weight = 0;
    mesh.materials = {m};
    return mesh;
}

struct Assets {
    std::unique_ptr<EnvironmentMaps> maps;
    std::unique_ptr<BackgroundImages> images;
};

struct StageClock {
    std::mutex mutex;
    StageSeconds seconds;
    void add(double StageSeconds::*stage, double s) {
        std::lock_guard<std::mutex> lock(mutex);
        seconds.*stage += s;
    }
};

// One view of one object: draw, render, write.
void render_view(const EmbreeDevice& device, const SingleRecipe& recipe,
                 const DatasetLayout& layout, const Model& model, const ShapeBvh& shape,
                 std::uint64_t key, const ViewSlot& slot, const Assets& assets, StageClock* clock) {
    const ObjectInfo& info = model.info;
    const SingleView view = sample_single_view(recipe, info.diagonal_mm(), recipe.seed, key,
                                               slot.view, assets.maps ? assets.maps->size() : 0,
                                               assets.images ? assets.images->size() : 0);
    Camera camera = recipe.camera;
    camera.cam_from_world = view.cam_from_world;
    const RigidTransform& cam_from_world = view.cam_from_world;

    FrameSetup setup;
    setup.instances.push_back({&shape, cam_from_world, false});
    std::optional<Mesh> ground;
    std::optional<ShapeBvh> ground_shape;
    if (recipe.background.type == BackgroundType::Ground) {
        ground.emplace(ground_plane(info, recipe.up_unit(), view.background_color));
        ground_shape.emplace(device, *ground);
        setup.instances.push_back({&*ground_shape, cam_from_world, true});
    }
    for (const ViewLight& light : view.lights) {
        if (light.type == LightType::Point) {
            setup.point_lights.push_back(
                {cam_from_world * light.position_world, light.emission.cast<float>()});
        } else {
            RectLight rect;
            rect.corner = cam_from_world * light.position_world;
            rect.edge_u = cam_from_world.rotate(light.edge_u_world);
            rect.edge_v = cam_from_world.rotate(light.edge_v_world);
            rect.radiance = light.emission.cast<float>();
            setup.rect_lights.push_back(rect);
        }
    }
    const Environment environment =
        view.environment_map >= 0
            ? assets.maps->environment(view.environment_map, view.environment_strength,
                                       view.environment_rotation_rad, recipe.up_unit(),
                                       cam_from_world)
            : Environment(view.sky_radiance.cast<float>());
    setup.environment = &environment;
    std::vector<Rgb> background_pixels;
    switch (recipe.background.type) {
        case BackgroundType::Constant:
            setup.background.kind = Background::Kind::Constant;
            setup.background.color = view.background_color.cast<float>();
            break;
        case BackgroundType::Images:
            background_pixels = assets.images->frame_background(
                view.background_image, camera.width, camera.height, view.background_crop01);
            setup.background.kind = Background::Kind::Image;
            setup.background.image = &background_pixels;
            break;
        case BackgroundType::Environment:
        case BackgroundType::Ground:
            setup.background.kind = Background::Kind::Environment;
            break;
    }

    RenderSettings settings;
    settings.spp = recipe.spp;
    settings.max_depth = recipe.max_depth;
    settings.clamp_indirect = float(recipe.clamp_indirect);
    settings.seed = recipe.seed;
    settings.frame_key = hash_keys({key, std::uint64_t(slot.view)});
    settings.lights_visible_to_camera = false;  // a dataset shows the object, not the studio
    const FrameImages images = render_frame(device, setup, camera, settings);
    clock->add(&StageSeconds::gt, images.timings.scene_s + images.timings.gt_s);
    clock->add(&StageSeconds::rgb, images.timings.rgb_s);

    const auto start = Clock::now();
    const DepthImage depth =
        depth_mm_to_png(images.depth_mm, images.width, images.height, recipe.depth_scale);
    const FrameImageFiles files = frame_image_files(images, depth);
    FrameRecord record;
    record.camera.K = camera.K;
    record.camera.depth_scale = recipe.depth_scale;
    record.camera.cam_from_world = cam_from_world;
    // The one annotated object; a ground plane is scenery (no gt entry, no masks).
    const ObjectImages& object = images.objects.at(0);
    SceneGtInstance gt;
    gt.obj_id = info.obj_id;
    gt.cam_from_model = cam_from_world;  // world = model frame
    record.gt.push_back(gt);
    record.gt_info.push_back(object.gt_info);
    record.meta = Json::array({scene_meta_instance(info)});
    write_frame(layout, recipe.split, slot.scene, slot.im_id, files, record);
    clock->add(&StageSeconds::write, seconds_since(start));
}

// OmniObject3D's categories, sorted: class id = index, the same whatever --only picks.
std::vector<std::string> class_list_of(const ObjectSet& set) {
    std::set<std::string> categories;
    for (const ObjectEntry& o : set.objects) categories.insert(o.category);
    return {categories.begin(), categories.end()};
}

CameraJson camera_json(const SingleRecipe& recipe) {
    CameraJson c;
    c.fx = recipe.camera.fx();
    c.fy = recipe.camera.fy();
    c.cx = recipe.camera.cx();
    c.cy = recipe.camera.cy();
    c.width = recipe.camera.width;
    c.height = recipe.camera.height;
    c.depth_scale = recipe.depth_scale;
    return c;
}

// Up to `views` RGB images of each object's first scene, read back from disk, so a resumed run
// draws the same sheet.
std::string write_contact_sheet(
    const DatasetLayout& layout, const SingleRecipe& recipe,
    const std::vector<std::pair<std::string, std::vector<ViewSlot>>>& objects, int views) {
    std::vector<ContactSheetRow> rows;
    constexpr size_t kMaxRows = 40;
    for (const auto& [name, slots] : objects) {
        if (rows.size() == kMaxRows) break;
        ContactSheetRow row;
        row.label = name;
        for (const ViewSlot& slot : slots) {
            if (int(row.thumbnails.size()) == views) break;
            const std::string path =
                layout.image_path(recipe.split, slot.scene, "rgb", slot.im_id, layout.rgb_ext);
            if (!frame_done(layout, recipe.split, slot.scene, slot.im_id)) continue;
            row.thumbnails.push_back(downscale_rgb(read_rgb_image(path), 128));
        }
        if (!row.thumbnails.empty()) rows.push_back(std::move(row));
    }
    if (rows.empty()) return "";
    const std::string path = (fs::path(layout.root) / "contact_sheet.png").string();
    write_contact_sheet_png(path, rows, 128);
    return path;
}

}  // namespace

SingleDatasetReport render_single_dataset(const SingleDatasetJob& job) {
    const auto start_all = Clock::now();
    const SingleRecipe& recipe = job.recipe;
    const int view_end = job.view_end < 0 ? recipe.views : job.view_end;
    if (job.view_begin < 0 || view_end <= job.view_begin || view_end > recipe.views)
        throw Error("--view-range", std::to_string(job.view_begin) + ":" +
                                        std::to_string(view_end) + " is not within the " +
                                        std::to_string(recipe.views) + " views");
    const ObjectSet set = open_object_set(job.objects);
    std::vector<int> selected;  // indices into set.objects
    for (const std::string& name : job.only) {
        const auto it = std::find_if(set.objects.begin(), set.objects.end(),
                                     [&](const ObjectEntry& o) { return o.name == name; });
        if (it == set.objects.end())
            throw Error(set.source, "has no object named '" + name + "' (--only)");
        selected.push_back(int(it - set.objects.begin()));
    }
    if (job.only.empty())
        for (size_t i = 0; i < set.objects.size(); ++i) selected.push_back(int(i));
    std::sort(selected.begin(), selected.end());
    selected.erase(std::unique(selected.begin(), selected.end()), selected.end());

    Assets assets;
    if (!recipe.environment.maps_folder.empty())
        assets.maps = std::make_unique<EnvironmentMaps>(
            list_image_files(recipe.environment.maps_folder, "environment maps"));
    if (recipe.background.type == BackgroundType::Images)
        assets.images = std::make_unique<BackgroundImages>(
            list_image_files(recipe.background.images_folder, "background images"));

    DatasetLayout layout;
    layout.root = job.out;
    layout.rgb_ext = rgb_extension(parse_rgb_format(recipe.rgb));
    claim_output_folder(layout, recipe, job.force);
    remove_stale_temporaries(layout.root);

    std::optional<tbb::global_control> threads;
    if (job.threads > 0)
        threads.emplace(tbb::global_control::max_allowed_parallelism, size_t(job.threads));

    SingleDatasetReport report;
    report.objects = int(selected.size());
    // Every selected view, and which of them are still to do.
    std::vector<std::pair<std::string, std::vector<ViewSlot>>> views_of;
    std::vector<std::vector<ViewSlot>> pending_of;
    size_t pending_total = 0;
    for (int index : selected) {
        const ObjectEntry& entry = set.objects[size_t(index)];
        std::vector<ViewSlot> all, pending;
        for (int v = job.view_begin; v < view_end; ++v) {
            ViewSlot slot{v, scene_name(entry.name, v / recipe.views_per_scene),
                          v % recipe.views_per_scene};
            if (!frame_done(layout, recipe.split, slot.scene, slot.im_id)) pending.push_back(slot);
            all.push_back(slot);
        }
        pending_total += pending.size();
        views_of.emplace_back(entry.name, std::move(all));
        pending_of.push_back(std::move(pending));
    }

    EmbreeDevice device;
    StageClock clock;
    Progress progress("render single", pending_total, "frames");
    for (size_t k = 0; k < selected.size(); ++k) {
        const ObjectEntry& entry = set.objects[size_t(selected[k])];
        const int obj_id = selected[k] + 1;  // the set's order: stable whatever --only picks
        const std::vector<ViewSlot>& all = views_of[k].second;
        const std::vector<ViewSlot>& pending = pending_of[k];
        std::set<std::string> scenes;
        for (const ViewSlot& slot : all) scenes.insert(slot.scene);
        const bool scenes_written =
            std::all_of(scenes.begin(), scenes.end(), [&](const std::string& s) {
                std::error_code ec;
                return fs::exists(fs::path(layout.scene_dir(recipe.split, s)) / "scene_gt.json",
                                  ec);
            });
        if (pending.empty() && !read_object_record(layout, obj_id).is_null()) {
            report.frames_total += int(all.size());
            report.frames_reused += int(all.size());
            if (!scenes_written)
                for (const std::string& s : scenes) write_scene_files(layout, recipe.split, s);
            report.scenes += int(scenes.size());
            continue;
        }

        auto start = Clock::now();
        Model model;
        try {
            model = load_model(entry.mesh_path, entry.unit_request());
            if (!(model.info.diagonal_mm() > 0))
                throw Error(entry.mesh_path, "has a degenerate (zero-size) bounding box");
            // The farthest surface a camera can see must fit the depth PNG's 16 bits.
            const double far_mm = (recipe.distance.hi + 0.5) * model.info.diagonal_mm();
            if (far_mm / recipe.depth_scale > 65535)
                throw Error(entry.mesh_path,
                            "seen from up to " + std::to_string(int(far_mm)) +
                                " mm, beyond the depth PNG's 65535 × depth_scale = " +
                                std::to_string(int(65535 * recipe.depth_scale)) +
                                " mm; raise the recipe's depth_scale or check the unit");
        } catch (const Error& e) {
            if (job.strict) throw;
            warn(e.file(), e.reason() + " — object " + entry.name + " skipped");
            report.broken.emplace_back(entry.name, e.what());
            progress.advance(pending.size());
            continue;
        }
        model.info.obj_id = obj_id;
        model.info.name = entry.name;
        model.info.category = entry.category;
        if (const auto annotation = find_symmetry_annotation(job.annotations, entry.name))
            apply_symmetry_annotation(*annotation, &model.info);

        const Json objects_entry = {
            {"name", entry.name},
            {"category", entry.category},
            {"mesh", entry.mesh},
            {"scale_to_mm", model.unit.mm_per_unit},
            {"symmetry_class", symmetry_class_name(model.info.symmetry_class())}};
        const Json previous = read_object_record(layout, obj_id);
        if (!previous.is_null() && previous != objects_entry) {
            if (!job.force)
                throw Error(layout.object_record_path(obj_id),
                            "object " + std::to_string(obj_id) + " was rendered as " +
                                previous.dump() + ", now it is " + objects_entry.dump() +
                                "; choose another --out or pass --force");
            for (const std::string& s : scenes)
                remove_tree(fs::path(layout.state_dir()) / "frames" / recipe.split / s);
        }
        std::error_code ec;
        fs::create_directories(fs::path(layout.root) / "models", ec);
        write_bop_ply(model, layout.model_path(obj_id));
        write_object_record(layout, model.info, objects_entry);
        const ShapeBvh shape(device, model.mesh);
        clock.add(&StageSeconds::load, seconds_since(start));
        report.objects_loaded++;

        // Views after a --force re-render of this object are all pending again.
        std::vector<ViewSlot> todo;
        for (const ViewSlot& slot : all)
            if (!frame_done(layout, recipe.split, slot.scene, slot.im_id)) todo.push_back(slot);
        const std::uint64_t key = object_key(entry.name);
        tbb::parallel_for(size_t(0), todo.size(), [&](size_t i) {
            render_view(device, recipe, layout, model, shape, key, todo[i], assets, &clock);
            progress.advance();
        });
        report.frames_total += int(all.size());
        report.frames_rendered += int(todo.size());
        report.frames_reused += int(all.size() - todo.size());
        for (const std::string& s : scenes) write_scene_files(layout, recipe.split, s);
        report.scenes += int(scenes.size());
    }
    progress.finish();

    write_dataset_root_files(layout, camera_json(recipe), class_list_of(set));
    if (job.contact_sheet_views > 0)
        report.contact_sheet =
            write_contact_sheet(layout, recipe, views_of, job.contact_sheet_views);
    report.seconds = clock.seconds;
    report.wall_s = seconds_since(start_all);
    return report;
}

}  // namespace ov9d
