// `ov9d render multi`: the multi-object half of OO3D-9D — objects dropped into a room, settled
// by physics, captured by cameras aimed at them; resumable and deterministic.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "job_options.h"
#include "ov9d/core/error.h"
#include "ov9d/core/progress.h"
#include "ov9d/generate/multi_dataset.h"

namespace ov9d::cli {
namespace {

void print_report(const MultiDatasetReport& r, const MultiOptions& opt) {
    std::printf(
        "render multi: %d scenes, %d frames (%d rendered, %d already done) in %d scene "
        "folders -> %s in %s\n",
        r.scenes, r.frames_total, r.frames_rendered, r.frames_reused, r.scene_folders,
        opt.out.c_str(), format_duration(r.wall_s).c_str());
    const StageSeconds& s = r.seconds;
    if (r.frames_rendered > 0)
        std::printf(
            "  %.2f frames/s; physics %.2f s per scene; time: load %.1f s, physics %.1f "
            "s, gt %.1f s, rgb %.1f s, write %.1f s\n",
            r.frames_rendered / r.wall_s, r.physics_s / std::max(1, r.scenes_simulated), s.load,
            r.physics_s, s.gt, s.rgb, s.write);
    if (r.physics_retries > 0)
        std::printf("  %d scenes drawn again after their physics failed\n", r.physics_retries);
    if (r.scenes_still_moving > 0)
        std::printf(
            "  %d scenes were still moving at the recipe's physics.max_time_s and are used as "
            "they stood (as BlenderProc does)\n",
            r.scenes_still_moving);
    if (r.objects_left_room > 0)
        std::printf("  %d objects left the room and are not annotated\n", r.objects_left_room);
    if (r.objects_reused > 0) {
        const int most = r.most_objects_drawn, size = std::max(1, r.object_set_size);
        std::printf(
            "  the object set's %d objects are fewer than the %d the largest scene drew: %d "
            "scenes drew with replacement (each object at most %d times in a scene)\n",
            r.object_set_size, most, r.objects_reused, (most + size - 1) / size);
    }
    if (r.frames_rescaled > 0)
        std::printf("  %d frames with a depth_scale above the recipe's\n", r.frames_rescaled);
    if (r.dropped_samples > 0)
        std::printf("  %lld radiance samples were NaN or infinite and count as black\n",
                    static_cast<long long>(r.dropped_samples));
    for (const auto& [name, error] : r.broken)
        std::printf("  skipped %s: %s\n", name.c_str(), error.c_str());
    if (!r.contact_sheet.empty()) std::printf("  contact sheet: %s\n", r.contact_sheet.c_str());
}

int render_multi_command(const MultiOptions& opt) {
    const MultiDatasetJob job = multi_job_of(opt);
    print_report(render_multi_dataset(job), opt);
    return 0;
}

}  // namespace

void add_render_multi_command(CLI::App& render, Action* action) {
    auto opt = std::make_shared<MultiOptions>();
    CLI::App* multi = render.add_subcommand(
        "multi",
        "Render multi-object scenes (OO3D-9D's second half): objects of a set dropped into a "
        "room, settled by physics, captured by cameras aimed at them.");
    multi->footer(
        "\nScenes go to <split>/<folder:06d>/ (BOP's train_pbr layout: images_per_folder "
        "images per folder) with rgb, depth, nocs, mask, mask_visib and "
        "scene_camera/gt/gt_info/meta.json; the root gets camera.json, class_list.json, "
        "objects.json, models/ and contact_sheet.png. The recipe's keys: scenes/README.md.\n"
        "Killed at any moment, the same command finishes the job without redoing finished "
        "frames; the result is byte-identical to an uninterrupted run, whatever --jobs is.\n\n"
        "Examples:\n"
        "  ov9d render multi --objects examples/objects --recipe scenes/oo3d9d_multi.json "
        "--annotations annotations --out /data/oo3d9d_multi\n"
        "  ov9d render multi --objects examples/objects --recipe scenes/oo3d9d_multi.json "
        "--out /tmp/multi --scenes 2 --jobs 2\n"
        "  ov9d render multi --objects examples/objects --recipe scenes/oo3d9d_multi.json "
        "--out /tmp/multi --only-scenes 1:2");
    add_multi_selection_options(multi, opt.get());
    multi->add_option("--out", opt->out, "dataset folder (refused if another recipe made it)")
        ->required();
    multi->add_option("--annotations", opt->annotations,
                      "folder of symmetry annotations <name>.json (default: none)");
    multi->add_option("--distractors", opt->distractors,
                      "a second object set, seen but never annotated (default: the recipe's)");
    multi->add_option("--jobs", opt->jobs, "threads (default: all cores)");
    multi->add_option("--unit", opt->unit,
                      "render only work unit i of N (its share of the scenes), into its own "
                      "--out; `ov9d merge` assembles the units");
    multi->add_flag("--strict", opt->strict, "stop at a broken mesh instead of skipping it");
    multi->add_flag("--force", opt->force,
                    "write into a folder another recipe (or not ov9d) made, rendering again");
    multi->callback([opt, action] { *action = [opt] { return render_multi_command(*opt); }; });
}

}  // namespace ov9d::cli
