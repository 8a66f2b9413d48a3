#include "ov9d/generate/multi_dataset.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>
#include <set>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/core/progress.h"
#include "ov9d/core/rng.h"
#include "ov9d/core/stopwatch.h"
#include "ov9d/generate/asset_folders.h"
#include "ov9d/generate/capture_camera.h"
#include "ov9d/generate/dataset_session.h"
#include "ov9d/generate/image_render_settings.h"
#include "ov9d/generate/object_library.h"
#include "ov9d/generate/room.h"
#include "ov9d/generate/scene_physics.h"
#include "ov9d/generate/settled_scene.h"
#include "ov9d/render/gt_passes.h"

namespace ov9d {

namespace {

// What makes the frames' bytes: the recipe without its scene count (more scenes extend a run).
Json run_identity(const MultiRecipe& recipe) {
    Json recipe_json = to_json(recipe);
    recipe_json.erase("scenes");
    return Json{{"command", "render multi"}, {"recipe", recipe_json}};
}

std::string folder_name(int folder) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d", folder);
    return name;
}

FrameId capture_frame(const MultiRecipe& recipe, int scene, int capture) {
    const ImageSlot slot = image_slot(recipe, scene, capture);
    return {recipe.split, folder_name(slot.folder), slot.im_id};
}

// What the captures of a run share, and what they count.
struct MultiRun {
    const MultiDatasetJob& job;
    DatasetSession& session;
    EmbreeDevice device;
    std::vector<std::string> room_images;
    std::vector<std::string> folders;  // every scene folder of the run: what a changed object's
                                       // forced registration makes render again
    std::set<int> registered;          // set indices whose model and record are written
    std::mutex mutex;
    MultiDatasetReport report;
    std::optional<Progress> progress;

    void add(double StageSeconds::*stage, double s) {
        std::lock_guard<std::mutex> lock(mutex);
        report.seconds.*stage += s;
    }
};

RenderSettings render_settings(const MultiRecipe& recipe, int scene_index, int capture) {
    RenderSettings settings = render_settings_of(recipe);
    settings.frame_key = hash_keys({std::uint64_t(scene_index), std::uint64_t(capture)});
    settings.lights_visible_to_camera = true;
    return settings;
}

void render_capture(MultiRun* run, const SettledScene& scene, std::uint64_t seed, int scene_index,
                    int capture) {
    const MultiRecipe& recipe = run->job.recipe;
    auto start = SteadyClock::now();
    const Camera camera =
        accepted_capture_camera(run->device, run->job.recipe, scene, seed, scene_index, capture);
    const double check_s = seconds_since(start);
    const FrameImages images = render_frame(run->device, scene.frame_setup(camera.cam_from_world),
                                            camera, render_settings(recipe, scene_index, capture));
    run->add(&StageSeconds::gt, check_s + images.timings.scene_s + images.timings.gt_s);
    run->add(&StageSeconds::rgb, images.timings.rgb_s);
    start = SteadyClock::now();
    const double depth_scale =
        run->session.write_frame(capture_frame(recipe, scene_index, capture), images, camera,
                                 recipe.depth_scale, scene.annotated(camera.cam_from_world));
    run->add(&StageSeconds::write, seconds_since(start));
    std::lock_guard<std::mutex> lock(run->mutex);
    run->report.frames_rendered++;
    run->report.frames_rescaled += depth_scale != recipe.depth_scale;
    run->report.dropped_samples += images.dropped_samples;
    run->progress->advance();
}

// The scene's draw with its objects settled; drawn again with the next seed (a bounded number
// of times) when physics explodes or no target stays in the room.
struct DrawnScene {
    MultiScene draw;
    SceneSettling settling;
    std::uint64_t seed = 0;
};

DrawnScene settle_drawn_scene(MultiRun* run, ObjectLibrary& targets, ObjectLibrary* distractors,
                              int scene_index) {
    const MultiRecipe& recipe = run->job.recipe;
    for (int retry = 0; retry <= run->job.physics_retries; ++retry) {
        DrawnScene scene;
        scene.seed = recipe.seed + std::uint64_t(retry);
        scene.draw =
            sample_multi_scene(recipe, targets.size(), distractors ? distractors->size() : 0,
                               scene.seed, scene_index, int(run->room_images.size()));
        std::vector<const LoadedObject*> slots;
        for (int index : scene.draw.objects) slots.push_back(targets.get(index));
        for (int index : scene.draw.distractors) slots.push_back(distractors->get(index));
        scene.settling = settle_scene(recipe, scene.seed, scene_index, scene.draw, slots);
        const bool any_target =
            std::any_of(scene.settling.objects.begin(), scene.settling.objects.end(),
                        [](const PlacedObject& o) { return o.target; });
        if (!scene.settling.exploded && any_target) return scene;
        warn(run->job.out,
             "scene " + std::to_string(scene_index) + ": " +
                 (scene.settling.exploded ? "physics exploded" : "no object stayed in the room") +
                 " with seed " + std::to_string(scene.seed) + "; drawn again");
        std::lock_guard<std::mutex> lock(run->mutex);
        run->report.physics_retries++;
    }
    throw Error(run->job.out, "scene " + std::to_string(scene_index) + ": physics failed " +
                                  std::to_string(run->job.physics_retries + 1) +
                                  " times (exploded or emptied the room)");
}

// One scene: its captures reused when all are done, else drawn, settled and rendered.
void render_scene(MultiRun* run, ObjectLibrary& targets, ObjectLibrary* distractors,
                  int scene_index) {
    const MultiRecipe& recipe = run->job.recipe;
    std::vector<int> pending;
    for (int c = 0; c < recipe.captures.count; ++c)
        if (!run->session.frame_done(capture_frame(recipe, scene_index, c))) pending.push_back(c);
    run->report.frames_total += recipe.captures.count;
    run->report.frames_reused += recipe.captures.count - int(pending.size());
    if (pending.empty()) return;

    auto start = SteadyClock::now();
    const double load_before = targets.load_s() + (distractors ? distractors->load_s() : 0);
    const DrawnScene drawn = settle_drawn_scene(run, targets, distractors, scene_index);
    const double load_s =
        targets.load_s() + (distractors ? distractors->load_s() : 0) - load_before;
    run->report.physics_s += seconds_since(start) - load_s;
    run->report.scenes_simulated++;
    run->add(&StageSeconds::load, load_s);
    run->report.objects_left_room += int(drawn.settling.left_room.size());
    if (!drawn.settling.at_rest) run->report.scenes_still_moving++;
    if (drawn.draw.objects_with_replacement) {
        run->report.objects_reused++;
        run->report.most_objects_drawn =
            std::max(run->report.most_objects_drawn, int(drawn.draw.objects.size()));
    }
    for (int index : drawn.draw.objects)
        if (const LoadedObject* object = targets.get(index);
            object && run->registered.insert(index).second)
            run->session.register_object(object->model,
                                         objects_entry(targets.entry(index), object->model),
                                         recipe.split, run->folders);
    const SettledScene scene(run->device, recipe, drawn.draw, drawn.settling.objects,
                             room_texture(drawn.draw.room_texture, run->room_images));
    tbb::parallel_for(size_t(0), pending.size(), [&](size_t i) {
        render_capture(run, scene, drawn.seed, scene_index, pending[i]);
    });
}

std::vector<std::string> class_list_of(const ObjectSet& set) {
    std::set<std::string> categories;
    for (const ObjectEntry& o : set.objects) categories.insert(o.category);
    return {categories.begin(), categories.end()};
}

// The contact sheet's rows of scenes [begin, end): a row a scene, at most `max_rows`.
std::vector<ContactSheetSource> scene_rows(const MultiRecipe& recipe, int begin, int end,
                                           int max_rows) {
    std::vector<ContactSheetSource> rows;
    for (int s = begin; s < end && int(rows.size()) < max_rows; ++s) {
        ContactSheetSource row{"scene " + std::to_string(s), {}};
        for (int c = 0; c < recipe.captures.count; ++c)
            row.frames.push_back(capture_frame(recipe, s, c));
        rows.push_back(std::move(row));
    }
    return rows;
}

UnitRecord multi_unit_record(const MultiDatasetJob& whole, int whole_end,
                             const MultiDatasetJob& part, int part_end) {
    UnitRecord record;
    record.unit = *part.unit;
    record.job = {{"command", "render multi"},
                  {"scenes", whole.recipe.scenes},
                  {"scene_range", {whole.scene_begin, whole_end}},
                  {"contact_rows", whole.contact_sheet_scenes}};
    for (int s = part.scene_begin; s < part_end; ++s)
        for (int c = 0; c < part.recipe.captures.count; ++c)
            record.frames.push_back(capture_frame(part.recipe, s, c));
    record.contact_rows =
        scene_rows(part.recipe, part.scene_begin, part_end, whole.contact_sheet_scenes);
    record.contact_per_row = part.recipe.captures.count;
    return record;
}

}  // namespace

std::vector<UnitPart> plan_multi_units(const MultiDatasetJob& job, int units) {
    if (units < 1) throw Error("--units", "must be at least 1");
    const int end = job.scene_end < 0 ? job.recipe.scenes : job.scene_end;
    std::vector<UnitPart> parts;
    for (int i = 0; i < units; ++i) {
        UnitPart part;
        part.unit = {i, units};
        const auto [b, e] = unit_slice(end - job.scene_begin, part.unit);
        part.frames = (e - b) * job.recipe.captures.count;
        if (e > b) part.items.push_back({"", job.scene_begin + int(b), job.scene_begin + int(e)});
        parts.push_back(std::move(part));
    }
    return parts;
}

MultiDatasetReport render_multi_dataset(const MultiDatasetJob& whole_job) {
    const auto start_all = SteadyClock::now();
    const MultiRecipe& recipe = whole_job.recipe;
    const int whole_end = whole_job.scene_end < 0 ? recipe.scenes : whole_job.scene_end;
    if (whole_job.scene_begin < 0 || whole_end <= whole_job.scene_begin ||
        whole_end > recipe.scenes)
        throw Error("--only-scenes", std::to_string(whole_job.scene_begin) + ":" +
                                         std::to_string(whole_end) + " is not within the " +
                                         std::to_string(recipe.scenes) + " scenes");
    // A unit renders its slice of the scenes; a scene is never split between units.
    MultiDatasetJob job = whole_job;
    if (job.unit) {
        const auto [b, e] = unit_slice(whole_end - whole_job.scene_begin, *job.unit);
        job.scene_begin = whole_job.scene_begin + int(b);
        job.scene_end = whole_job.scene_begin + int(e);
    }
    const int scene_end = job.scene_end < 0 ? recipe.scenes : job.scene_end;
    ObjectSet target_set = open_object_set(job.objects);
    const std::string distractor_source =
        job.distractors.empty() ? recipe.distractors.objects : job.distractors;
    DatasetLayout layout;
    layout.root = job.out;
    layout.rgb_ext = rgb_extension(parse_rgb_format(recipe.rgb));
    Json identity = run_identity(recipe);
    if (job.unit) identity["unit"] = format_unit_spec(*job.unit);
    DatasetSession session(layout, identity, job.force);
    if (job.unit)
        write_unit_record(layout, multi_unit_record(whole_job, whole_end, job, scene_end));
    std::optional<tbb::global_control> threads;
    if (job.threads > 0)
        threads.emplace(tbb::global_control::max_allowed_parallelism, size_t(job.threads));

    MultiRun run{job, session, EmbreeDevice(), {}, {}, {}, {}, {}, {}};
    for (int s = job.scene_begin; s < scene_end; ++s) {
        const std::string folder = capture_frame(recipe, s, 0).scene;
        if (run.folders.empty() || run.folders.back() != folder) run.folders.push_back(folder);
    }
    if (!recipe.room.textures_folder.empty())
        run.room_images = list_image_files(recipe.room.textures_folder, "room textures");
    const std::vector<std::string> class_list = class_list_of(target_set);
    ObjectLibrary targets(run.device, std::move(target_set), job.annotations, job.strict);
    std::optional<ObjectLibrary> distractors;
    if (!distractor_source.empty())
        distractors.emplace(run.device, open_object_set(distractor_source), "", job.strict);
    size_t pending = 0;
    for (int s = job.scene_begin; s < scene_end; ++s)
        for (int c = 0; c < recipe.captures.count; ++c)
            pending += !session.frame_done(capture_frame(recipe, s, c));
    run.progress.emplace("render multi", pending, "frames");

    std::set<std::string> folders;
    for (int s = job.scene_begin; s < scene_end; ++s) {
        render_scene(&run, targets, distractors ? &*distractors : nullptr, s);
        const std::string folder = capture_frame(recipe, s, 0).scene;
        // A folder's scene files once its last scene of the run is done, not after every scene.
        if (s + 1 == scene_end || capture_frame(recipe, s + 1, 0).scene != folder)
            session.write_scene(recipe.split, folder);
        folders.insert(folder);
    }
    run.progress->finish();
    session.write_root_files(camera_json_of(recipe.camera, recipe.depth_scale), class_list);

    MultiDatasetReport& report = run.report;
    report.scenes = scene_end - job.scene_begin;
    report.scene_folders = int(folders.size());
    report.object_set_size = targets.size();
    report.broken = targets.broken();
    if (distractors)
        for (const auto& b : distractors->broken()) report.broken.push_back(b);
    if (job.contact_sheet_scenes > 0)
        report.contact_sheet = session.write_contact_sheet(
            scene_rows(recipe, job.scene_begin, scene_end, job.contact_sheet_scenes),
            recipe.captures.count);
    report.wall_s = seconds_since(start_all);
    return report;
}

}  // namespace ov9d
