// `ov9d shard`: a dataset into WebDataset tar shards (bop_toolkit's BOP-webdataset + NOCS, 9D).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "ov9d/core/error.h"
#include "ov9d/core/progress.h"
#include "ov9d/core/stopwatch.h"
#include "ov9d/generate/merge_units.h"
#include "ov9d/shard/shard_dataset.h"

namespace ov9d::cli {
namespace {

struct ShardCommandOptions {
    ShardSettings settings;
    std::string samples = "image";
    std::optional<std::uint64_t> seed;
};

int shard_command(ShardCommandOptions& opt) {
    ShardSettings s = opt.settings;
    if (s.dataset.empty() == s.units.empty())
        throw Error("",
                    "give the dataset: --dataset DIR, or the work units of one job: --units "
                    "DIR...");
    if (!s.units.empty()) s.units = check_units(s.units);
    s.samples = parse_sample_kind(opt.samples);
    s.order.seed = opt.seed;
    std::optional<Progress> progress;
    s.on_start = [&](std::size_t images) { progress.emplace("shard", images, "images"); };
    s.on_image = [&] {
        if (progress) progress->advance();
    };
    const SteadyClock::time_point start = SteadyClock::now();
    const ShardReport r = shard_dataset(s);
    if (progress) progress->finish();
    const double seconds = seconds_since(start);
    std::printf(
        "shard: %lld images → %lld %s samples in %d shards (%d kept from an earlier run, "
        "%lld samples written now)\n",
        r.images, r.samples, sample_kind_name(s.samples), r.shards, r.shards_kept, r.written);
    if (r.written > 0)
        std::printf("wrote %.1f MB in %.1f s, %.0f MB/s\n", r.bytes_written / 1e6, seconds,
                    seconds > 0 ? r.bytes_written / 1e6 / seconds : 0.0);
    for (const auto& [reason, n] : r.skipped)
        std::printf("  %lld instances skipped: %s\n", n, reason.c_str());
    std::printf("shards: %s (key_to_shard.json, shards.json)\n", s.out.c_str());
    return 0;
}

}  // namespace

void add_shard_command(CLI::App& app, Action* action) {
    auto opt = std::make_shared<ShardCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "shard",
        "Write a dataset (single- or multi-object) as WebDataset tar shards that PyTorch loaders "
        "stream: bop_toolkit's BOP-webdataset members (rgb, depth.png, camera.json, gt.json, "
        "gt_info.json, mask.json and mask_visib.json as COCO RLE) plus nocs.png and gt9d.json "
        "(per instance obj_id, category, class_id, R, t, size, symmetries). Byte-identical for "
        "the same input; resumable; a killed run leaves no shard that looks finished.");
    cmd->footer(
        "\nSamples are images (key {scene}_{im_id:06d}) or, with --samples instance, each "
        "visible instance cropped as OV9D's loader does (key {scene}_{im_id:06d}_{gt:06d}; "
        "centre of bbox_visib, side 1.5 × max(w, h) capped at 480, resized to 480 × 480; "
        "camera.json holds the crop box and the crop's intrinsics).\n\n"
        "Examples:\n"
        "  ov9d shard --dataset /tmp/oo3d9d_single --out /tmp/shards\n"
        "  ov9d shard --dataset /tmp/oo3d9d_single --out /tmp/shards_train \\\n"
        "      --splits /tmp/splits.json --split train --shuffle-seed 1 --max-count 500\n"
        "  ov9d shard --dataset /tmp/oo3d9d_multi --samples instance --out /tmp/crops \\\n"
        "      --max-bytes 1000000000\n"
        "  ov9d shard --units /scratch/job/unit_0 /scratch/job/unit_1 --out /tmp/shards\n"
        "  ov9d check /tmp/shards                     verify the shards\n"
        "  python3 -c \"import tarfile; print(tarfile.open('/tmp/shards/shard-000000.tar')"
        ".getnames()[:9])\"");
    cmd->add_option("--dataset", opt->settings.dataset, "dataset root (BOP layout)");
    cmd->add_option("--units", opt->settings.units,
                    "instead of --dataset: the unit folders of one `render --unit i/N` job, "
                    "read in place (no merge); the shards are those of their merged dataset")
        ->expected(1, -1);
    cmd->add_option("--out", opt->settings.out, "folder of the shards")->required();
    cmd->add_option("--split", opt->settings.split,
                    "with --splits: which of its splits (train, test_unseen_category, "
                    "test_unseen_instance, test_unseen_view); without: a split folder of the "
                    "dataset (default: all)");
    cmd->add_option("--splits", opt->settings.splits, "splits.json from `ov9d split`");
    cmd->add_option("--samples", opt->samples, "image (default) or instance")
        ->check(CLI::IsMember({"image", "instance"}));
    cmd->add_option("--max-count", opt->settings.max_count, "samples per shard (default 1000)")
        ->check(CLI::Range(1, 1 << 30));
    cmd->add_option("--max-bytes", opt->settings.max_bytes,
                    "bytes per shard file at most (default: no limit)");
    cmd->add_option("--shuffle-seed", opt->seed,
                    "shuffle across shards: scenes in a seeded order, images shuffled within "
                    "windows of whole scenes (default: the dataset's order)");
    cmd->add_option("--shuffle-window", opt->settings.order.window_images,
                    "images per shuffle window (default 20000; memory grows with it)")
        ->check(CLI::Range(1, 1 << 30));
    cmd->add_option("--min-visib-fract", opt->settings.crop.min_visib_fract,
                    "instance samples: skip instances with visib_fract <= this (default 0.2)")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--min-box", opt->settings.crop.min_box_px,
                    "instance samples: skip instances whose visible box is under this many "
                    "pixels on its longer side (default 50)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--jobs,-j", opt->settings.jobs, "threads (0 = all cores)")
        ->check(CLI::NonNegativeNumber);
    cmd->callback([opt, action] { *action = [opt] { return shard_command(*opt); }; });
}

}  // namespace ov9d::cli
