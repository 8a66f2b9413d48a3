// `ov9d annotate export` and `ov9d annotate import`: reviewed annotations out to BOP's
// models_info.json or Omni6DPose's cutoop metadata; cutoop's labels in as proposals.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "ov9d/core/error.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/symmetry/annotation_export.h"
#include "ov9d/symmetry/propose_set.h"

namespace ov9d::cli {
namespace {

struct ExportCommandOptions {
    std::string annotations, objects, to, cutoop, unit;
};

int export_command(const ExportCommandOptions& opt) {
    if (opt.to.empty() == opt.cutoop.empty())
        throw Error("annotate export", "give exactly one of --to FILE and --cutoop FILE");
    const ObjectSet set = open_set_option(opt.objects, opt.unit);
    const ExportReport report = opt.to.empty() ? export_cutoop(opt.annotations, set, opt.cutoop)
                                               : export_models_info(opt.annotations, set, opt.to);
    for (const ExportEntry& e : report.objects) {
        std::printf("obj %-4d %-24s %-10s %s%s%s\n", e.obj_id, e.name.c_str(),
                    export_state_name(e.state), symmetry_class_name(e.symmetry_class),
                    e.lost.empty() ? "" : "  (cutoop cannot say: ",
                    e.lost.empty() ? "" : (e.lost + ")").c_str());
    }
    std::printf(
        "%d exported, %d rejected (no symmetries), %d unreviewed, %d without an "
        "annotation; wrote %s\n",
        report.count(ExportState::Exported), report.count(ExportState::Rejected),
        report.count(ExportState::Unreviewed), report.count(ExportState::Missing),
        (opt.to.empty() ? opt.cutoop : opt.to).c_str());
    return 0;
}

struct ImportCommandOptions {
    std::string cutoop, out;
};

int import_command(const ImportCommandOptions& opt) {
    const std::vector<ImportEntry> entries =
        import_cutoop(opt.cutoop, opt.out, std::string("cutoop import (ov9d ") + OV9D_VERSION + ")",
                      utc_timestamp_now());
    int written = 0;
    for (const ImportEntry& e : entries) {
        std::printf("%-24s %s\n", e.name.c_str(), e.detail.c_str());
        written += e.written;
    }
    std::printf("%d proposals imported, %d kept (reviewed or unreadable); files in %s\n", written,
                static_cast<int>(entries.size()) - written, opt.out.c_str());
    return 0;
}

}  // namespace

void add_annotate_export_commands(CLI::App* annotate, Action* action) {
    auto opt = std::make_shared<ExportCommandOptions>();
    CLI::App* exp = annotate->add_subcommand(
        "export",
        "Write the reviewed symmetries of DIR into BOP's models_info.json (--to) or Omni6DPose's "
        "object metadata with cutoop SymLabels (--cutoop), for every object of --objects.");
    exp->footer(
        "\nOnly a person's verdict is exported: accepted and edited files give their symmetries, "
        "rejected ones none, and objects still 'proposed' or without a file get none and are "
        "counted as unreviewed. obj ids follow the set's order from 1, as `render single|multi` "
        "number them. cutoop labels name 90° and 180° turns and continuous axes about the model "
        "axes only; what a label cannot say is printed per object.\n\n"
        "Examples:\n"
        "  ov9d annotate export annotations --objects examples/objects --to models_info.json\n"
        "  ov9d annotate export annotations --objects examples/objects --cutoop obj_meta.json");
    exp->add_option("dir", opt->annotations, "annotations folder")->required();
    exp->add_option("--objects", opt->objects, "object set the annotations are of")->required();
    exp->add_option("--to", opt->to, "models_info.json to write");
    exp->add_option("--cutoop", opt->cutoop, "cutoop object metadata JSON to write");
    exp->add_option("--unit", opt->unit, "unit of a discovered tree's meshes: mm, cm or m");
    exp->callback([opt, action] { *action = [opt] { return export_command(*opt); }; });

    auto iopt = std::make_shared<ImportCommandOptions>();
    CLI::App* imp = annotate->add_subcommand(
        "import",
        "Import cutoop SymLabels (Omni6DPose's object metadata, or {name: label}) into "
        "DIR as proposals to review.");
    imp->footer(
        "\nEach instance becomes DIR/<name>.json with status 'proposed'; reviewed files are "
        "kept.\n\n"
        "Examples:\n"
        "  ov9d annotate import --cutoop obj_meta.json --out annotations\n"
        "  ov9d annotate serve examples/objects --annotations annotations");
    imp->add_option("--cutoop", iopt->cutoop, "cutoop object metadata JSON")->required();
    imp->add_option("--out", iopt->out, "annotations folder to write")->required();
    imp->callback([iopt, action] { *action = [iopt] { return import_command(*iopt); }; });
}

}  // namespace ov9d::cli
