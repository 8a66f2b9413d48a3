// `ov9d check DATASET`: verifies a BOP dataset (ours or not), or a folder of `ov9d shard`'s tar
// shards, and prints what is wrong.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "ov9d/check/dataset_check.h"
#include "ov9d/core/progress.h"
#include "ov9d/shard/shard_check.h"

namespace ov9d::cli {
namespace {

struct CheckCommandOptions {
    std::string dataset;
    bool json = false;
    int max_findings = 20;
    bool no_models = false;
    bool allow_depth_holes = false;
};

// The report on stdout: JSON, or one line per finding and `summary`. Returns the exit code.
int print_report(const CheckReport& report, const Json& json, const std::string& summary,
                 const CheckCommandOptions& opt) {
    if (opt.json) {
        std::printf("%s\n", json.dump(2).c_str());
        return report.ok() ? 0 : 1;
    }
    OmittedFindings omitted;
    for (const Finding* f : limit_findings(report, opt.max_findings, &omitted))
        std::printf("%s\n", format_finding(*f).c_str());
    for (const auto& [key, n] : omitted)
        std::printf("… and %d more %s findings of check %s\n", n, severity_name(key.first),
                    key.second.c_str());
    std::printf("%s\n", summary.c_str());
    return report.ok() ? 0 : 1;
}

int check_command(const CheckCommandOptions& opt) {
    // One progress line per phase on stderr; stdout stays the report.
    std::optional<Progress> progress;
    auto on_phase = [&progress](const char* unit, std::size_t total) {
        if (progress) progress->finish();
        progress.emplace("check", total, unit);
    };
    auto on_item = [&progress] {
        if (progress) progress->advance();
    };
    if (is_shard_folder(opt.dataset)) {
        const ShardCheckReport report = check_shards(opt.dataset, {on_phase, on_item});
        if (progress) progress->finish();
        return print_report(report, to_json(report, opt.max_findings), shard_summary_line(report),
                            opt);
    }
    CheckOptions options;
    options.models = !opt.no_models;
    options.allow_depth_holes = opt.allow_depth_holes;
    options.on_phase = on_phase;
    options.on_item = on_item;
    const CheckReport report = check_dataset(opt.dataset, options);
    if (progress) progress->finish();
    return print_report(report, to_json(report, opt.max_findings), summary_line(report), opt);
}

}  // namespace

void add_check_command(CLI::App& app, Action* action) {
    auto opt = std::make_shared<CheckCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "check",
        "Verify a BOP dataset, ours or not: files exist and decode, sizes match the camera, "
        "masks agree with depth and scene_gt_info.json, poses are rotations in front of the "
        "camera, NOCS maps equal the NOCS of the back-projected depth, models_info.json matches "
        "the models. Or verify a folder of `ov9d shard`'s tar shards: every shard reads to its "
        "end, each sample has its members, adjacent and in order, RLE masks decode to "
        "camera.json's size, key_to_shard.json and shards.json agree with the shards, no key "
        "twice.");
    cmd->footer(
        "\nPrints one line per finding, `error: <file>: im <id> gt <g>: <what>` (also warning: and "
        "info:), then a summary line. Exit code 0 when there is no error (warnings allowed), 1 "
        "otherwise. A folder holding shard-*.tar files (and no scene folders) is checked as "
        "shards; --no-models and --allow-depth-holes do not apply to it.\n\n"
        "Examples:\n"
        "  ov9d check /tmp/fuze                          (the output of `ov9d render frame`)\n"
        "  ov9d check /tmp/shards                        (the output of `ov9d shard`)\n"
        "  ov9d check --no-models datasets/ycbv          (skip reloading every model)\n"
        "  ov9d check --allow-depth-holes datasets/lm    (sensor depth: holes under masks are "
        "warnings)\n"
        "  ov9d check --json --max-findings 0 out/oo3d9d_single > report.json");
    cmd->add_option("dataset", opt->dataset,
                    "dataset root (camera.json, models/, <split>/<scene>), or a shard folder "
                    "(shard-000000.tar …)")
        ->required();
    cmd->add_flag("--json", opt->json, "print the report as JSON on stdout");
    cmd->add_option("--max-findings", opt->max_findings,
                    "findings shown per check and severity, 0 = all")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_flag("--no-models", opt->no_models,
                  "do not load models/*.ply to compare with models_info.json (the slow part)");
    cmd->add_flag("--allow-depth-holes", opt->allow_depth_holes,
                  "zero depth under mask_visib is a warning, not an error (sensor depth)");
    cmd->callback([opt, action] { *action = [opt] { return check_command(*opt); }; });
}

}  // namespace ov9d::cli
