// `ov9d plan single|multi … --units N`: how `--unit i/N` cuts a job, as JSON, and with
// --unit-dirs which units are not finished yet (to resubmit just those).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "job_options.h"
#include "ov9d/core/error.h"
#include "ov9d/generate/work_unit.h"
#include "ov9d/io/dataset_writer.h"

namespace ov9d::cli {
namespace {

struct PlanOptions {
    int units = 0;
    std::string unit_dirs;  // a pattern with {i}, e.g. /scratch/units/unit_{i}
    bool incomplete = false;
};

std::string unit_dir(const std::string& pattern, int i) {
    const auto at = pattern.find("{i}");
    if (at == std::string::npos)
        throw Error("--unit-dirs", "'" + pattern + "' needs {i} where the unit's number goes");
    return pattern.substr(0, at) + std::to_string(i) + pattern.substr(at + 3);
}

// Whether the unit folder holds all its planned frames (a missing folder: not started).
bool unit_complete(const std::string& dir, const UnitSpec& unit) {
    DatasetLayout layout;
    layout.root = dir;
    try {
        const UnitRecord record = read_unit_record(layout);
        if (record.unit.index != unit.index || record.unit.count != unit.count) return false;
        for (const FrameId& f : record.frames)
            if (!frame_done(layout, f.split, f.scene, f.im_id)) return false;
        return true;
    } catch (const Error&) {
        return false;
    }
}

int print_plan(const std::string& command, const std::vector<UnitPart>& parts,
               const PlanOptions& plan) {
    Json units = Json::array(), incomplete = Json::array();
    long long total = 0;
    for (const UnitPart& p : parts) {
        Json items = Json::array();
        for (const UnitPart::Item& item : p.items)
            items.push_back(item.name.empty()
                                ? Json{{"scenes", {item.begin, item.end}}}
                                : Json{{"object", item.name}, {"views", {item.begin, item.end}}});
        Json unit = {{"unit", format_unit_spec(p.unit)}, {"frames", p.frames}, {"work", items}};
        if (!plan.unit_dirs.empty()) {
            const std::string dir = unit_dir(plan.unit_dirs, p.unit.index);
            const bool complete = unit_complete(dir, p.unit);
            unit["dir"] = dir;
            unit["complete"] = complete;
            if (!complete) incomplete.push_back(p.unit.index);
        }
        total += p.frames;
        units.push_back(unit);
    }
    if (plan.incomplete) {
        // One line, comma separated: what `sbatch --array=` takes.
        std::string line;
        for (const Json& i : incomplete) line += (line.empty() ? "" : ",") + i.dump();
        std::printf("%s\n", line.c_str());
        return 0;
    }
    Json out = {{"command", command}, {"units", units}, {"total_frames", total}};
    if (!plan.unit_dirs.empty()) out["incomplete"] = incomplete;
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
}

void add_plan_options(CLI::App* cmd, PlanOptions* plan) {
    cmd->add_option("--units", plan->units, "how many units the job is cut into")
        ->required()
        ->check(CLI::Range(1, 1 << 20));
    cmd->add_option("--unit-dirs", plan->unit_dirs,
                    "the units' --out, with {i} for the unit's number: says which are complete");
    cmd->add_flag("--incomplete", plan->incomplete,
                  "print only the numbers of the units not complete, comma separated (needs "
                  "--unit-dirs), for `sbatch --array=`");
}

}  // namespace

void add_plan_command(CLI::App& app, Action* action) {
    CLI::App* cmd = app.add_subcommand(
        "plan",
        "Print how a render job is cut into work units (`render single|multi --unit i/N`): "
        "each unit's frames and work, and which units' folders are not complete yet.");
    cmd->require_subcommand(1);
    cmd->footer(
        "\nExamples:\n"
        "  ov9d plan single --objects examples/objects --recipe scenes/oo3d9d_single.json "
        "--views 10 --units 4\n"
        "  ov9d plan multi --objects examples/objects --recipe scenes/oo3d9d_multi.json "
        "--scenes 100 --units 8\n"
        "  ov9d plan single --objects examples/objects --recipe scenes/oo3d9d_single.json "
        "--units 4 --unit-dirs '/scratch/units/unit_{i}' --incomplete   (prints e.g. 1,3)\n\n"
        "The JSON lists each unit's frames and its work: {\"object\", \"views\": [begin, end)} "
        "items for single-object jobs, {\"scenes\": [begin, end)} for multi-object jobs (ranges "
        "half-open, as --view-range and --only-scenes take them).");

    auto single = std::make_shared<SingleOptions>();
    auto single_plan = std::make_shared<PlanOptions>();
    CLI::App* s = cmd->add_subcommand("single", "plan a `render single` job");
    add_single_selection_options(s, single.get());
    add_plan_options(s, single_plan.get());
    s->callback([=] {
        *action = [=] {
            if (single_plan->incomplete && single_plan->unit_dirs.empty())
                throw Error("--incomplete", "needs --unit-dirs");
            return print_plan("render single",
                              plan_single_units(single_job_of(*single), single_plan->units),
                              *single_plan);
        };
    });

    auto multi = std::make_shared<MultiOptions>();
    auto multi_plan = std::make_shared<PlanOptions>();
    CLI::App* m = cmd->add_subcommand("multi", "plan a `render multi` job");
    add_multi_selection_options(m, multi.get());
    add_plan_options(m, multi_plan.get());
    m->callback([=] {
        *action = [=] {
            if (multi_plan->incomplete && multi_plan->unit_dirs.empty())
                throw Error("--incomplete", "needs --unit-dirs");
            return print_plan("render multi",
                              plan_multi_units(multi_job_of(*multi), multi_plan->units),
                              *multi_plan);
        };
    });
}

}  // namespace ov9d::cli
