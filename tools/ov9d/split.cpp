// `ov9d split --dataset D --out splits.json`: OV9D's evaluation splits (unseen categories,
// instances and views) of a dataset, as rules `ov9d shard --splits` applies to every image.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "ov9d/shard/splits.h"

namespace ov9d::cli {
namespace {

struct SplitCommandOptions {
    std::string dataset;
    std::string out;
    SplitSettings settings;
};

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
}

// The first few obj_ids of a list, "obj 3, obj 17, … (12 in all)".
std::string some_objects(const std::vector<int>& obj_ids) {
    const std::size_t shown = std::min<std::size_t>(obj_ids.size(), 8);
    std::string text;
    for (std::size_t i = 0; i < shown; ++i)
        text += (i ? ", obj " : "obj ") + std::to_string(obj_ids[i]);
    if (shown < obj_ids.size()) text += ", …";
    return text;
}

void print_summary(const Splits& splits) {
    std::printf("%-22s %10s %10s\n", "split", "images", "instances");
    for (int s = 0; s < kSplitCount; ++s)
        std::printf("%-22s %10d %10d\n", split_name(Split(s)), splits.counts[std::size_t(s)].images,
                    splits.counts[std::size_t(s)].instances);
    const SplitSettings& settings = splits.settings;
    std::printf(
        "held out: %zu instances (%d of each known category with more than %d), up to %d views of "
        "each other known instance; seed %llu\n",
        splits.unseen_instances.size(), settings.instances_per_category, settings.min_instances,
        settings.views_per_instance, static_cast<unsigned long long>(settings.seed));
    if (!splits.absent_categories.empty())
        std::printf("not in the dataset: %s\n", joined(splits.absent_categories).c_str());
    if (!splits.instances_short_of_views.empty())
        std::printf(
            "short of views: %zu %s fewer than %d held-out views (too few images; each keeps one "
            "in train): %s\n",
            splits.instances_short_of_views.size(),
            splits.instances_short_of_views.size() == 1 ? "instance has" : "instances have",
            settings.views_per_instance, some_objects(splits.instances_short_of_views).c_str());
}

int split_command(SplitCommandOptions opt) {
    // `--test-categories ''` asks for none.
    auto& categories = opt.settings.test_categories;
    categories.erase(std::remove(categories.begin(), categories.end(), ""), categories.end());
    const Splits splits = make_splits(opt.dataset, opt.settings);
    write_splits_json(opt.out, splits);
    print_summary(splits);
    std::printf("splits: %s\n", opt.out.c_str());
    return 0;
}

}  // namespace

void add_split_command(CLI::App& app, Action* action) {
    auto opt = std::make_shared<SplitCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "split",
        "Choose OV9D's evaluation splits of a dataset: unseen categories (OV9D's ten by default), "
        "unseen instances (2 of each known category with more than 20), unseen views (50 of each "
        "other known instance); everything else is train. Deterministic from the seed.");
    cmd->footer(
        "\nWrites splits.json: the settings, the held-out instances and views, and the images and "
        "instances of each split (" +
        split_names() +
        "). An image is of an unseen category if one of its objects is, else of an unseen instance "
        "if one of its objects is held out, else an unseen view if listed, else train. Each known "
        "instance keeps at least one image in train. Requested categories that no image shows are "
        "reported, not an error.\n\n"
        "Examples:\n"
        "  ov9d split --dataset /tmp/oo3d9d_single --out /tmp/splits.json\n"
        "  ov9d split --dataset /tmp/oo3d9d_single --out splits.json --seed 7\n"
        "  ov9d split --dataset /tmp/oo3d9d_multi --out splits.json --test-categories "
        "mouse,bowl --views-per-instance 10\n"
        "  ov9d split --dataset /tmp/oo3d9d_single --out splits.json --test-categories ''   "
        "(no unseen categories)");
    cmd->add_option("--dataset", opt->dataset, "dataset root (BOP layout with objects.json)")
        ->required();
    cmd->add_option("--out", opt->out, "splits.json to write")->required();
    cmd->add_option("--test-categories", opt->settings.test_categories,
                    "unseen categories, comma or space separated ('' for none)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--seed", opt->settings.seed, "seed of the held-out instances and views")
        ->capture_default_str();
    cmd->add_option("--min-instances", opt->settings.min_instances,
                    "a known category loses instances only when it has more than this many")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--instances-per-category", opt->settings.instances_per_category,
                    "instances held out of each such category")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--views-per-instance", opt->settings.views_per_instance,
                    "views held out of each other known instance")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->callback([opt, action] { *action = [opt] { return split_command(*opt); }; });
}

}  // namespace ov9d::cli
