// ov9d: category-level 9D object pose datasets, estimation and evaluation.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "ov9d/core/error.h"

namespace {

const char* kDescription =
    "ov9d — category-level 9D object pose: datasets from scanned meshes (BOP format with NOCS),\n"
    "symmetry annotation, pose estimation and evaluation.\n\n"
    "Examples:\n"
    "  ov9d info examples/objects                 objects, sizes and diameters of a set\n"
    "  ov9d info --unit m tests/data/meshes/fuze.obj\n"
    "  ov9d info --json datasets/oo3d9d_single    scenes, images and objects of a dataset\n"
    "  ov9d render frame --object tests/data/meshes/fuze.obj --unit m --out /tmp/fuze --spp 16\n"
    "  ov9d render single --objects examples/objects --recipe scenes/oo3d9d_single.json\n"
    "      --annotations annotations --views 10 --out /tmp/oo3d9d_single\n"
    "  ov9d render multi --objects examples/objects --recipe scenes/oo3d9d_multi.json\n"
    "      --annotations annotations --scenes 2 --out /tmp/oo3d9d_multi\n"
    "  ov9d plan single --objects examples/objects --recipe scenes/oo3d9d_single.json --units 4\n"
    "  ov9d render single --objects examples/objects --recipe scenes/oo3d9d_single.json\n"
    "      --annotations annotations --unit 1/4 --out /tmp/units/unit_1   one of 4 work units\n"
    "  ov9d merge /tmp/units/unit_* --out /tmp/oo3d9d_single     the units into one dataset\n"
    "  ov9d check /tmp/oo3d9d_single               verify a BOP dataset, ours or not\n"
    "  ov9d estimate --dataset /tmp/oo3d9d_single --method nocs --nocs gt --out pred.json\n"
    "  ov9d eval --dataset /tmp/oo3d9d_single --pred pred.json --out /tmp/report\n"
    "  ov9d vis --dataset /tmp/oo3d9d_single --pred pred.json --out /tmp/vis\n"
    "  ov9d annotate propose examples/objects --out /tmp/annotations   symmetry proposals\n"
    "  ov9d split --dataset /tmp/oo3d9d_single --out /tmp/splits.json  OV9D's test splits\n"
    "  ov9d shard --dataset /tmp/oo3d9d_single --out /tmp/shards       WebDataset shards\n";

}  // namespace

int main(int argc, char** argv) {
    CLI::App app(kDescription, "ov9d");
    app.set_version_flag("--version", std::string("ov9d ") + OV9D_VERSION);
    app.require_subcommand(1);
    app.fallthrough(false);

    ov9d::cli::Action action;
    ov9d::cli::add_info_command(app, &action);
    ov9d::cli::add_render_command(app, &action);
    ov9d::cli::add_check_command(app, &action);
    ov9d::cli::add_estimate_command(app, &action);
    ov9d::cli::add_eval_command(app, &action);
    ov9d::cli::add_vis_command(app, &action);
    ov9d::cli::add_plan_command(app, &action);
    ov9d::cli::add_merge_command(app, &action);
    ov9d::cli::add_split_command(app, &action);
    ov9d::cli::add_shard_command(app, &action);
    ov9d::cli::add_annotate_command(app, &action);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        return action ? action() : 0;
    } catch (const ov9d::Error& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
    }
    return 1;
}
