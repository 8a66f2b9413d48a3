// `ov9d merge UNIT_DIRS… --out DATASET`: the work units of one job into one dataset.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "ov9d/generate/merge_units.h"

namespace ov9d::cli {

void add_merge_command(CLI::App& app, Action* action) {
    struct Options {
        std::vector<std::string> units;
        std::string out;
        bool force = false;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "merge",
        "Assemble the work units of one render job (`render single|multi --unit i/N`, each in "
        "its own folder) into the dataset one process would have written, byte for byte.");
    cmd->footer(
        "\nChecks first, writing nothing when a check fails: every unit of the job is given "
        "once, all were made with the same recipe, object set, seed and selection (the "
        "difference is named), and every frame each unit planned is rendered. Files are "
        "hard-linked when the units are on the same file system, else copied.\n\n"
        "Examples:\n"
        "  ov9d merge /scratch/units/unit_* --out /data/oo3d9d_single\n"
        "  ov9d merge u0 u1 u2 u3 --out merged && ov9d check merged");
    cmd->add_option("units", opt->units, "the unit folders")->required();
    cmd->add_option("--out", opt->out, "the dataset to write")->required();
    cmd->add_flag("--force", opt->force, "write into a folder another recipe (or not ov9d) made");
    cmd->callback([opt, action] {
        *action = [opt] {
            const MergeReport r = merge_units(opt->units, opt->out, opt->force);
            std::printf("merge: %d units, %lld frames, %d scenes, %d objects -> %s (%s)\n", r.units,
                        r.frames, r.scenes, r.objects, opt->out.c_str(),
                        r.linked ? "hard links" : "copies");
            return 0;
        };
    });
}

}  // namespace ov9d::cli
