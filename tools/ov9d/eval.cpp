// `ov9d eval --dataset D --pred predictions.json --out REPORT`: the paper's metrics, symmetry-
// aware, with the report table on stdout.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "ov9d/eval/evaluate.h"

namespace ov9d::cli {
namespace {

struct EvalCommandOptions {
    std::string dataset, pred, out;
    std::string compat;
    std::string iou = "oriented";
    int jobs = 0;
};

int eval_command(const EvalCommandOptions& opt) {
    EvalJob job;
    job.dataset = opt.dataset;
    job.predictions = opt.pred;
    job.out = opt.out;
    job.iou_kind = opt.iou == "aabb" ? IouKind::Aabb : IouKind::Oriented;
    job.compat_nocs = opt.compat == "nocs";
    job.threads = opt.jobs;
    const EvalOutcome o = evaluate(job);
    std::printf("%s\n", o.markdown.c_str());
    if (o.report.unmatched_predictions)
        std::fprintf(stderr, "warning: %d predictions name no annotated instance of %s\n",
                     o.report.unmatched_predictions, opt.dataset.c_str());
    std::printf(
        "report: %s/report.md, report.json, instances.csv, curves.png, curves.svg "
        "(%d instances in %.2f s)\n",
        opt.out.c_str(), o.report.instances, o.seconds);
    return 0;
}

}  // namespace

void add_eval_command(CLI::App& app, Action* action) {
    auto opt = std::make_shared<EvalCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "eval",
        "Score predictions against a dataset's ground truth as OV9D does: 3D IoU@25/50/75 of "
        "the 9D boxes, n° m cm, and the relative precision Rel n° m cm, per category, per "
        "symmetry class (NS/DS/CS) and their mean; symmetry-aware from models_info.json.");
    cmd->footer(
        "\nWrites REPORT/report.md (the table, also printed), report.json (every number, "
        "fractions in [0, 1]), instances.csv (each instance's errors) and the precision curves "
        "curves.png and curves.svg.\n\n"
        "Examples:\n"
        "  ov9d eval --dataset /tmp/oo3d9d_single --pred oracle.json --out report_oracle\n"
        "  ov9d eval --dataset /tmp/oo3d9d_single --pred pca.json --out report_pca --iou aabb\n"
        "  ov9d eval --dataset /tmp/oo3d9d_single --pred net.json --out report_net --compat nocs");
    cmd->add_option("--dataset", opt->dataset, "dataset root (BOP layout, models_info.json)")
        ->required();
    cmd->add_option("--pred", opt->pred, "predictions.json (ov9d estimate's format)")->required();
    cmd->add_option("--out", opt->out, "report folder (created)")->required();
    cmd->add_option("--iou", opt->iou,
                    "oriented: exact IoU of the boxes; aabb: of their camera-frame axis-aligned "
                    "boxes")
        ->check(CLI::IsMember({"oriented", "aabb"}))
        ->capture_default_str();
    cmd->add_option("--compat", opt->compat,
                    "nocs: also NOCS_CVPR2019 utils.py's numbers (VOC AP, its IoU and errors)")
        ->check(CLI::IsMember({"nocs"}));
    cmd->add_option("--jobs,-j", opt->jobs, "threads (0 = all cores)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->callback([opt, action] { *action = [opt] { return eval_command(*opt); }; });
}

}  // namespace ov9d::cli
