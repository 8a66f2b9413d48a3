// Each subcommand registers itself on the top-level app; main() runs the one chosen.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

#include "ov9d/mesh/object_set.h"

namespace ov9d::cli {

// A subcommand's action, run after parsing; returns the process exit code.
using Action = std::function<int()>;

// The object set at `path` (a manifest, its folder, or a tree), a tree's meshes in `unit`
// ("mm", "cm", "m"; "" = each file's own) as the --unit option gives it.
ObjectSet open_set_option(const std::string& path, const std::string& unit);

// Registers `ov9d info` and stores its action in *action when it is the one chosen.
void add_info_command(CLI::App& app, Action* action);

// Registers the `ov9d render` group (`render frame`, `render single`).
void add_render_command(CLI::App& app, Action* action);

// Registers `render single` under the render group (tools/ov9d/render_single.cpp).
void add_render_single_command(CLI::App& render, Action* action);

// Registers `render multi` under the render group (tools/ov9d/render_multi.cpp).
void add_render_multi_command(CLI::App& render, Action* action);

// Registers `ov9d check DATASET` (tools/ov9d/check.cpp).
void add_check_command(CLI::App& app, Action* action);

// Registers `ov9d estimate` (tools/ov9d/estimate.cpp).
void add_estimate_command(CLI::App& app, Action* action);

// Registers `ov9d eval` (tools/ov9d/eval.cpp).
void add_eval_command(CLI::App& app, Action* action);

// Registers `ov9d vis` (tools/ov9d/vis.cpp).
void add_vis_command(CLI::App& app, Action* action);

// Registers `ov9d split` (tools/ov9d/split.cpp).
void add_split_command(CLI::App& app, Action* action);

// Registers `ov9d plan single|multi` (tools/ov9d/plan.cpp).
void add_plan_command(CLI::App& app, Action* action);

// Registers `ov9d merge` (tools/ov9d/merge.cpp).
void add_merge_command(CLI::App& app, Action* action);

// Registers `ov9d shard` (tools/ov9d/shard.cpp).
void add_shard_command(CLI::App& app, Action* action);

// Registers the `ov9d annotate` group (tools/ov9d/annotate.cpp).
void add_annotate_command(CLI::App& app, Action* action);

// Registers `annotate export` and `annotate import` (tools/ov9d/annotate_export.cpp).
void add_annotate_export_commands(CLI::App* annotate, Action* action);

// Registers `annotate serve` (tools/ov9d/annotate_serve.cpp).
void add_annotate_serve_command(CLI::App* annotate, Action* action);

}  // namespace ov9d::cli
