#include "ov9d/generate/single_dataset.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <optional>
#include <set>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/core/progress.h"
#include "ov9d/core/stopwatch.h"
#include "ov9d/generate/dataset_session.h"
#include "ov9d/generate/object_library.h"
#include "ov9d/generate/single_frame.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/symmetry/annotation_file.h"

namespace ov9d {

namespace {

// What makes the frames' bytes: the recipe without its view count (more views extend a run).
Json run_identity(const SingleRecipe& recipe) {
    Json recipe_json = to_json(recipe);
    recipe_json.erase("views");
    return Json{{"command", "render single"}, {"recipe", recipe_json}};
}

std::string scene_name(const std::string& object, int part) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "_%03d", part);
    return object + suffix;
}

// One selected object and its views [view_begin, view_end): the frames they go to.
struct ObjectPlan {
    const ObjectEntry* entry = nullptr;
    int obj_id = 0;  // the set's order: stable whatever --only picks
    std::vector<int> views;
    std::vector<FrameId> frames;  // frames[i] shows views[i]
    std::vector<std::string> scenes;
};

// Objects in set order (--only picks, without repeats); throws on an unknown name.
std::vector<ObjectPlan> plan_objects(const ObjectSet& set, const SingleDatasetJob& job,
                                     int view_end) {
    std::vector<int> selected;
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

    const SingleRecipe& recipe = job.recipe;
    std::vector<ObjectPlan> plans;
    for (int index : selected) {
        ObjectPlan plan;
        plan.entry = &set.objects[size_t(index)];
        plan.obj_id = index + 1;
        std::set<std::string> scenes;
        for (int v = job.view_begin; v < view_end; ++v) {
            const FrameId frame{recipe.split,
                                scene_name(plan.entry->name, v / recipe.views_per_scene),
                                v % recipe.views_per_scene};
            plan.views.push_back(v);
            plan.frames.push_back(frame);
            if (scenes.insert(frame.scene).second) plan.scenes.push_back(frame.scene);
        }
        plans.push_back(std::move(plan));
    }
    return plans;
}

// The unit's slice of the frames, in the order one process renders them; objects left without
// a frame are dropped.
std::vector<ObjectPlan> unit_plans(std::vector<ObjectPlan> plans, const UnitSpec& unit) {
    long long total = 0;
    for (const ObjectPlan& p : plans) total += (long long)p.frames.size();
    const auto [begin, end] = unit_slice(total, unit);
    std::vector<ObjectPlan> kept;
    long long index = 0;
    for (ObjectPlan& plan : plans) {
        ObjectPlan part = plan;
        part.views.clear();
        part.frames.clear();
        part.scenes.clear();
        for (size_t i = 0; i < plan.frames.size(); ++i, ++index) {
            if (index < begin || index >= end) continue;
            part.views.push_back(plan.views[i]);
            part.frames.push_back(plan.frames[i]);
            if (part.scenes.empty() || part.scenes.back() != plan.frames[i].scene)
                part.scenes.push_back(plan.frames[i].scene);
        }
        if (!part.frames.empty()) kept.push_back(std::move(part));
    }
    return kept;
}

// What decides a unit's part besides run.json's identity: the selection and the view range.
Json unit_job(const SingleDatasetJob& job, const std::vector<ObjectPlan>& all, int view_end) {
    Json names = Json::array();
    for (const ObjectPlan& p : all) names.push_back(p.entry->name);
    return {{"command", "render single"},
            {"views", job.recipe.views},
            {"objects", names},
            {"view_range", {job.view_begin, view_end}}};
}

UnitRecord single_unit_record(const SingleDatasetJob& job, const std::vector<ObjectPlan>& all,
                              const std::vector<ObjectPlan>& part, int view_end) {
    UnitRecord record;
    record.unit = *job.unit;
    record.job = unit_job(job, all, view_end);
    for (const ObjectPlan& plan : part) {
        record.frames.insert(record.frames.end(), plan.frames.begin(), plan.frames.end());
        record.contact_rows.push_back({plan.entry->name, plan.frames});
    }
    record.contact_per_row = job.contact_sheet_views;
    return record;
}

// Indices into plan.frames of the frames not done yet.
std::vector<size_t> pending_frames(const DatasetSession& session, const ObjectPlan& plan) {
    std::vector<size_t> pending;
    for (size_t i = 0; i < plan.frames.size(); ++i)
        if (!session.frame_done(plan.frames[i])) pending.push_back(i);
    return pending;
}

RecipeAssets load_assets(const SingleRecipe& recipe) {
    RecipeAssets assets;
    if (!recipe.environment.maps_folder.empty())
        assets.maps = std::make_unique<EnvironmentMaps>(
            list_image_files(recipe.environment.maps_folder, "environment maps"));
    if (recipe.background.type == BackgroundType::Images)
        assets.images = std::make_unique<BackgroundImages>(
            list_image_files(recipe.background.images_folder, "background images"));
    return assets;
}

// The canonical model of a set entry, named and annotated; throws ov9d::Error when its mesh is
// broken.
Model load_object(const ObjectPlan& plan, const SingleDatasetJob& job) {
    const ObjectEntry& entry = *plan.entry;
    Model model = load_model(entry.mesh_path, entry.unit_request());
    if (!(model.info.diagonal_mm() > 0))
        throw Error(entry.mesh_path, "has a degenerate (zero-size) bounding box");
    model.info.obj_id = plan.obj_id;
    model.info.name = entry.name;
    model.info.category = entry.category;
    apply_reviewed_annotation_file(job.annotations, entry.name, &model.info);
    return model;
}

struct StageClock {
    std::mutex mutex;
    StageSeconds seconds;
    int frames_rescaled = 0;           // written with a depth_scale above the recipe's
    std::int64_t dropped_samples = 0;  // non-finite radiance samples, counted as black
    int frames_with_dropped = 0;
    void add(double StageSeconds::*stage, double s) {
        std::lock_guard<std::mutex> lock(mutex);
        seconds.*stage += s;
    }
    void count_rescaled() {
        std::lock_guard<std::mutex> lock(mutex);
        ++frames_rescaled;
    }
    void count_dropped(std::int64_t samples) {
        std::lock_guard<std::mutex> lock(mutex);
        dropped_samples += samples;
        ++frames_with_dropped;
    }
};

// Renders and writes the pending views of one loaded object, in parallel.
void render_views(const EmbreeDevice& device, const DatasetSession& session,
                  const SingleDatasetJob& job, const ObjectPlan& plan,
                  const std::vector<size_t>& todo, const Model& model, const ShapeBvh& shape,
                  const RecipeAssets& assets, StageClock* clock, Progress* progress) {
    const std::uint64_t key = object_key(plan.entry->name);
    tbb::parallel_for(size_t(0), todo.size(), [&](size_t i) {
        const size_t k = todo[i];
        const SingleFrame frame(device, job.recipe, model.info, shape, key, plan.views[k], assets);
        const FrameImages images =
            render_frame(device, frame.setup(), frame.camera(), frame.settings());
        clock->add(&StageSeconds::gt, images.timings.scene_s + images.timings.gt_s);
        clock->add(&StageSeconds::rgb, images.timings.rgb_s);
        if (images.dropped_samples > 0) clock->count_dropped(images.dropped_samples);
        const auto start = SteadyClock::now();
        // The one annotated object; a ground plane is scenery (no gt entry, no masks).
        const double depth_scale =
            session.write_frame(plan.frames[k], images, frame.camera(), job.recipe.depth_scale,
                                {{&model.info, frame.camera().cam_from_world}});  // world = model
        clock->add(&StageSeconds::write, seconds_since(start));
        if (depth_scale != job.recipe.depth_scale) clock->count_rescaled();
        progress->advance();
    });
}

// What every object of a run shares.
struct RunContext {
    const SingleDatasetJob& job;
    DatasetSession& session;
    const RecipeAssets& assets;
    EmbreeDevice device;
    StageClock clock;
    Progress progress;
};

// One object: its frames reused when all are done, else loaded, registered, rendered and its
// scenes written; a broken mesh is skipped (or, when strict, stops the run).
void render_object(const ObjectPlan& plan, RunContext* run, SingleDatasetReport* report) {
    const std::string& split = run->job.recipe.split;
    DatasetSession& session = run->session;
    const std::vector<size_t> pending = pending_frames(session, plan);
    if (pending.empty() && !session.recorded_object(plan.obj_id).is_null()) {
        report->frames_total += int(plan.frames.size());
        report->frames_reused += int(plan.frames.size());
        for (const std::string& s : plan.scenes)
            if (!session.scene_written(split, s)) session.write_scene(split, s);
        report->scenes += int(plan.scenes.size());
        return;
    }
    const auto start = SteadyClock::now();
    Model model;
    try {
        model = load_object(plan, run->job);
    } catch (const Error& e) {
        if (run->job.strict) throw;
        warn(e.file(), e.reason() + " — object " + plan.entry->name + " skipped");
        report->broken.emplace_back(plan.entry->name, e.what());
        run->progress.advance(pending.size());
        return;
    }
    session.register_object(model, objects_entry(*plan.entry, model), split, plan.scenes);
    const ShapeBvh shape(run->device, model.mesh);
    run->clock.add(&StageSeconds::load, seconds_since(start));
    report->objects_loaded++;
    // After a --force re-render of a changed object, all its views are pending again.
    const std::vector<size_t> todo = pending_frames(session, plan);
    render_views(run->device, session, run->job, plan, todo, model, shape, run->assets, &run->clock,
                 &run->progress);
    report->frames_total += int(plan.frames.size());
    report->frames_rendered += int(todo.size());
    report->frames_reused += int(plan.frames.size() - todo.size());
    for (const std::string& s : plan.scenes) session.write_scene(split, s);
    report->scenes += int(plan.scenes.size());
}

// OmniObject3D's categories, sorted: class id = index, the same whatever --only picks.
std::vector<std::string> class_list_of(const ObjectSet& set) {
    std::set<std::string> categories;
    for (const ObjectEntry& o : set.objects) categories.insert(o.category);
    return {categories.begin(), categories.end()};
}

}  // namespace

std::vector<UnitPart> plan_single_units(const SingleDatasetJob& job, int units) {
    if (units < 1) throw Error("--units", "must be at least 1");
    const int view_end = job.view_end < 0 ? job.recipe.views : job.view_end;
    const ObjectSet set = open_object_set(job.objects);
    const std::vector<ObjectPlan> all = plan_objects(set, job, view_end);
    std::vector<UnitPart> parts;
    for (int i = 0; i < units; ++i) {
        UnitPart part;
        part.unit = {i, units};
        for (const ObjectPlan& plan : unit_plans(all, part.unit)) {
            part.frames += (long long)plan.frames.size();
            part.items.push_back({plan.entry->name, plan.views.front(), plan.views.back() + 1});
        }
        parts.push_back(std::move(part));
    }
    return parts;
}

SingleDatasetReport render_single_dataset(const SingleDatasetJob& job) {
    const auto start_all = SteadyClock::now();
    const SingleRecipe& recipe = job.recipe;
    const int view_end = job.view_end < 0 ? recipe.views : job.view_end;
    if (job.view_begin < 0 || view_end <= job.view_begin || view_end > recipe.views)
        throw Error("--view-range", std::to_string(job.view_begin) + ":" +
                                        std::to_string(view_end) + " is not within the " +
                                        std::to_string(recipe.views) + " views");
    const ObjectSet set = open_object_set(job.objects);
    const std::vector<ObjectPlan> all_plans = plan_objects(set, job, view_end);
    const std::vector<ObjectPlan> plans = job.unit ? unit_plans(all_plans, *job.unit) : all_plans;
    const RecipeAssets assets = load_assets(recipe);

    DatasetLayout layout;
    layout.root = job.out;
    layout.rgb_ext = rgb_extension(parse_rgb_format(recipe.rgb));
    Json identity = run_identity(recipe);
    if (job.unit) identity["unit"] = format_unit_spec(*job.unit);
    DatasetSession session(layout, identity, job.force);
    if (job.unit) write_unit_record(layout, single_unit_record(job, all_plans, plans, view_end));

    std::optional<tbb::global_control> threads;
    if (job.threads > 0)
        threads.emplace(tbb::global_control::max_allowed_parallelism, size_t(job.threads));

    SingleDatasetReport report;
    report.objects = int(plans.size());
    size_t pending_total = 0;
    for (const ObjectPlan& plan : plans) pending_total += pending_frames(session, plan).size();
    RunContext run{job,          session,
                   assets,       EmbreeDevice(),
                   StageClock(), Progress("render single", pending_total, "frames")};
    for (const ObjectPlan& plan : plans) render_object(plan, &run, &report);
    run.progress.finish();

    session.write_root_files(camera_json_of(recipe.camera, recipe.depth_scale), class_list_of(set));
    if (job.contact_sheet_views > 0) {
        std::vector<ContactSheetSource> rows;
        for (const ObjectPlan& plan : plans) rows.push_back({plan.entry->name, plan.frames});
        report.contact_sheet = session.write_contact_sheet(rows, job.contact_sheet_views);
    }
    report.seconds = run.clock.seconds;
    report.frames_rescaled = run.clock.frames_rescaled;
    report.dropped_samples = run.clock.dropped_samples;
    report.frames_with_dropped = run.clock.frames_with_dropped;
    report.wall_s = seconds_since(start_all);
    return report;
}

}  // namespace ov9d
