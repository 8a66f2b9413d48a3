// `ov9d annotate propose`: the machine's symmetry proposals for an object set, one annotation
// file per object, for a person to review.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "ov9d/core/error.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/symmetry/propose_set.h"

namespace ov9d::cli {
namespace {

struct ProposeCommandOptions {
    std::string set;
    std::string out;
    int jobs = 0;
    std::string unit;
};

const char* result_name(ProposeResult r) {
    switch (r) {
        case ProposeResult::Written:
            return "proposed";
        case ProposeResult::Kept:
            return "kept";
        case ProposeResult::Failed:
            return "failed";
    }
    return "";
}

int propose_command(const ProposeCommandOptions& opt) {
    const ObjectSet set = open_set_option(opt.set, opt.unit);
    ProposeOptions options;
    options.out_dir = opt.out;
    options.by = std::string("ov9d ") + OV9D_VERSION + " annotate propose";
    options.threads = opt.jobs;
    const ProposeReport report = propose_annotations(set, options);
    // One line per object on stdout: what it got, for a person to skim before reviewing.
    for (const ProposeOutcome& o : report.objects) {
        std::printf("%-24s %-8s ", o.name.c_str(), result_name(o.result));
        if (o.result == ProposeResult::Written) {
            const SymmetryProposal& p = o.proposal;
            std::printf("%-10s%s%s  %zu discrete, %zu continuous  %.2f s\n",
                        symmetry_class_name(p.symmetry_class), p.approximate ? " approximate" : "",
                        p.texture_breaks ? " texture-breaks" : "", p.symmetries_discrete.size(),
                        p.symmetries_continuous.size(), o.seconds);
        } else {
            std::printf("%s\n", o.detail.c_str());
        }
    }
    std::printf("%d proposed, %d kept (reviewed or unreadable), %d failed; files in %s\n",
                report.count(ProposeResult::Written), report.count(ProposeResult::Kept),
                report.count(ProposeResult::Failed), opt.out.c_str());
    return report.count(ProposeResult::Failed) ? 1 : 0;
}

}  // namespace

void add_annotate_command(CLI::App& app, Action* action) {
    CLI::App* annotate = app.add_subcommand(
        "annotate", "Symmetry annotation: the machine proposes, a person confirms.");
    annotate->require_subcommand(1);
    annotate->footer(
        "\nExamples:\n"
        "  ov9d annotate propose examples/objects --out /tmp/annotations\n"
        "  ov9d annotate serve examples/objects --annotations /tmp/annotations   (then open "
        "http://127.0.0.1:8080/)\n"
        "  ov9d annotate export /tmp/annotations --objects examples/objects --to models_info.json\n"
        "  ov9d annotate import --cutoop obj_meta.json --out /tmp/annotations");

    auto opt = std::make_shared<ProposeCommandOptions>();
    CLI::App* propose = annotate->add_subcommand(
        "propose",
        "Propose each object's rotational symmetries (axes, n-fold 2..12 or continuous, flips "
        "across a continuous axis), scored in shape and texture, into DIR/<name>.json with "
        "status 'proposed'.");
    propose->footer(
        "\nFiles whose status is not 'proposed' (accepted, rejected, edited, or a hand-written "
        "file without a status) are never overwritten. One line per object on stdout; exit code "
        "1 if some mesh failed to load (the others still get their proposals).\n\n"
        "Examples:\n"
        "  ov9d annotate propose examples/objects --out /tmp/annotations\n"
        "  ov9d annotate propose raw_scans --unit mm --out annotations --jobs 2\n"
        "  ov9d render single --objects examples/objects --annotations /tmp/annotations "
        "--recipe scenes/oo3d9d_single.json --out /tmp/ds");
    propose->add_option("set", opt->set, "object set: objectset.json, its folder, or a tree")
        ->required();
    propose->add_option("--out", opt->out, "annotations folder to write")->required();
    propose->add_option("--jobs", opt->jobs, "threads (default: all cores)");
    propose->add_option("--unit", opt->unit, "unit of a discovered tree's meshes: mm, cm or m");
    propose->callback([opt, action] { *action = [opt] { return propose_command(*opt); }; });
    add_annotate_export_commands(annotate, action);
    add_annotate_serve_command(annotate, action);
}

}  // namespace ov9d::cli
