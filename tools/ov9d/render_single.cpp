// `ov9d render single`: the single-object half of OO3D-9D — many views of every object of a set,
// one scene folder per object, resumable and deterministic.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "job_options.h"
#include "ov9d/core/error.h"
#include "ov9d/core/progress.h"
#include "ov9d/generate/single_dataset.h"

namespace ov9d::cli {
namespace {

int render_single_command(const SingleOptions& opt) {
    const SingleDatasetJob job = single_job_of(opt);
    const SingleDatasetReport r = render_single_dataset(job);
    const StageSeconds& s = r.seconds;
    const double busy = s.load + s.gt + s.rgb + s.write;
    const auto share = [&](double x) { return busy > 0 ? 100 * x / busy : 0.0; };
    std::printf(
        "render single: %d objects, %d scenes, %d frames (%d rendered, %d already done) "
        "-> %s in %s\n",
        r.objects - int(r.broken.size()), r.scenes, r.frames_total, r.frames_rendered,
        r.frames_reused, opt.out.c_str(), format_duration(r.wall_s).c_str());
    if (r.frames_rendered > 0)
        std::printf(
            "  %.2f frames/s; time shares: load %.0f%%, gt %.0f%%, rgb %.0f%%, write "
            "%.0f%%\n",
            r.frames_rendered / r.wall_s, share(s.load), share(s.gt), share(s.rgb), share(s.write));
    if (r.frames_rescaled > 0)
        std::printf(
            "  %d frames with a depth_scale above the recipe's %g (see scene_camera.json): "
            "their farthest depth would not fit 16 bits\n",
            r.frames_rescaled, job.recipe.depth_scale);
    if (r.dropped_samples > 0)
        std::printf(
            "  %lld radiance samples in %d frames were NaN or infinite and count as black "
            "(see the warnings)\n",
            static_cast<long long>(r.dropped_samples), r.frames_with_dropped);
    for (const auto& [name, error] : r.broken)
        std::printf("  skipped %s: %s\n", name.c_str(), error.c_str());
    if (!r.contact_sheet.empty()) std::printf("  contact sheet: %s\n", r.contact_sheet.c_str());
    return 0;
}

}  // namespace

void add_render_single_command(CLI::App& render, Action* action) {
    auto opt = std::make_shared<SingleOptions>();
    CLI::App* single = render.add_subcommand(
        "single",
        "Render many views of each object of a set into a BOP dataset with NOCS maps "
        "(OO3D-9D's single-object data).");
    single->footer(
        "\nEach object gets scene folders <split>/<name>_<part>/ (rgb, depth, nocs, mask, "
        "mask_visib, scene_camera/gt/gt_info/meta.json); the root gets camera.json, "
        "class_list.json, objects.json, models/ (BOP PLY + models_info.json), "
        "models_info_with_symmetry.json and contact_sheet.png. Symmetries come from "
        "--annotations/<name>.json. The recipe's keys: scenes/README.md.\n"
        "Killed at any moment, the same command finishes the job without redoing finished "
        "frames; the result is byte-identical to an uninterrupted run, whatever --jobs is.\n\n"
        "Examples:\n"
        "  ov9d render single --objects examples/objects --recipe scenes/oo3d9d_single.json "
        "--annotations annotations --out /data/oo3d9d_single\n"
        "  ov9d render single --objects examples/objects --recipe scenes/oo3d9d_single.json "
        "--out /tmp/demo --views 10 --jobs 2\n"
        "  ov9d render single --objects examples/objects --recipe scenes/oo3d9d_single.json "
        "--out /tmp/one --only bottle_001 --view-range 17:18\n"
        "  ov9d render single --objects examples/objects --recipe scenes/oo3d9d_single.json "
        "--views 10 --unit 2/4 --out /tmp/units/unit_2   (then: ov9d merge /tmp/units/unit_* "
        "--out /tmp/merged)");
    add_single_selection_options(single, opt.get());
    single->add_option("--out", opt->out, "dataset folder (refused if another recipe made it)")
        ->required();
    single->add_option("--annotations", opt->annotations,
                       "folder of symmetry annotations <name>.json (default: none)");
    single->add_option("--jobs", opt->jobs, "threads (default: all cores)");
    single->add_option("--unit", opt->unit,
                       "render only work unit i of N (i/N: a Slurm array task's share), into "
                       "its own --out; `ov9d merge` assembles the units");
    single->add_flag("--strict", opt->strict, "stop at a broken mesh instead of skipping it");
    single->add_flag("--force", opt->force,
                     "write into a folder another recipe (or not ov9d) made, rendering again");
    single->callback([opt, action] { *action = [opt] { return render_single_command(*opt); }; });
}

}  // namespace ov9d::cli
