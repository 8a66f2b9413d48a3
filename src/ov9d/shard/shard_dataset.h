// `ov9d shard`: a BOP dataset (single- or multi-object) into WebDataset tar shards, as
// bop_toolkit's BOP-webdataset lays them out, plus ov9d's NOCS maps and 9D ground truth.
//
// Same input and settings, same bytes: members in a fixed order with fixed metadata
// (tar_shard_writer.h), samples in a seeded order (sample_order.h) that does not depend on the
// thread count. Memory is bounded by one shuffle window's annotations and a few samples in
// flight, whatever the dataset's size. Resumable: finished shards are never rewritten; a rerun
// checks that they hold the keys its order expects (else it stops: the dataset or the settings
// changed) and continues after them. A shard file is only ever a whole shard.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ov9d/shard/instance_crop.h"
#include "ov9d/shard/sample_order.h"

namespace ov9d {

enum class SampleKind { Image, Instance };
const char* sample_kind_name(SampleKind kind);          // "image", "instance"
SampleKind parse_sample_kind(const std::string& name);  // throws ov9d::Error

struct ShardSettings {
    std::string dataset, out;
    // Instead of `dataset`: the work units of one job (`render --unit i/N`), read in place as
    // the dataset their merge would be, so the shards are those of the merged dataset. The
    // caller checks that they belong together and are finished (merge_units.h: check_units).
    std::vector<std::string> units;
    // With `splits`: one split of that splits.json ("train", …). Without: one split folder of
    // the dataset ("train", "train_pbr"); "" takes every folder.
    std::string split;
    std::string splits;  // a splits.json from `ov9d split`, or ""
    SampleKind samples = SampleKind::Image;
    InstanceCropSettings crop;
    int max_count = 1000;         // samples per shard
    std::uint64_t max_bytes = 0;  // bytes per shard file, 0 = no limit
    SampleOrderSettings order;
    int jobs = 0;  // threads building samples, 0 = all cores
    // Progress: on_start(images) once, on_image() after each image (written or skipped).
    std::function<void(std::size_t images)> on_start;
    std::function<void()> on_image;
};

struct ShardReport {
    int shards = 0;         // finished shards in the folder
    int shards_kept = 0;    // of those, finished by an earlier run and kept
    long long samples = 0;  // samples in all shards
    long long written = 0;  // samples written by this run
    long long images = 0;   // images selected (split)
    std::uint64_t bytes_written = 0;
    std::map<std::string, long long> skipped;  // instance crops skipped, by reason kind
};

// Throws ov9d::Error naming the file or option at fault: a dataset that is not BOP, a missing
// models_info.json, a split or splits.json that does not exist, a sample larger than
// max_bytes, an output folder another run is writing or that holds shards of other settings.
ShardReport shard_dataset(const ShardSettings& settings);

}  // namespace ov9d
