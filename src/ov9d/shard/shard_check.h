// `ov9d check SHARDS_DIR`: verifies a folder of WebDataset tar shards as `ov9d shard` writes them
// (shard_dataset.h) — every shard reads to its end, each sample has its members once, adjacent
// and in kSampleSuffixOrder, its JSON parses, its RLE masks decode to camera.json's size, one
// mask and one gt_info / gt9d entry per gt.json instance, image headers of camera.json's size,
// no key twice, key_to_shard.json and shards.json agree with what the shards hold.
//
// Stable check names, for tools: "tar", "metadata" (warning), "members", "member_order",
// "adjacent", "duplicate_key", "json", "rle", "instances", "image_size", "key_to_shard",
// "shards_json", "shard_files", "temporary" (warning).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "ov9d/check/dataset_check.h"
#include "ov9d/io/bop_json.h"

namespace ov9d {

struct ShardCheckOptions {
    // Progress: on_phase("shards", total) once, on_item() after each shard, from any thread.
    std::function<void(const char* unit, std::size_t total)> on_phase;
    std::function<void()> on_item;
};

// A CheckReport (root = the folder; findings in finding_less order, each finding's scene the
// shard's file name, or "" for the folder's own files) with what a shard folder counts instead
// of scenes and images.
struct ShardCheckReport : CheckReport {
    int shards = 0;         // shard-NNNNNN.tar files checked
    long long samples = 0;  // samples read (a key counted once per shard)
    long long members = 0;  // sample members read
};

// Whether `folder` is a shard folder rather than a dataset: it holds a shard-*.tar file and is
// not a BOP dataset (no scene folders).
bool is_shard_folder(const std::string& folder);

// Checks the shards in `folder`, in parallel (oneTBB); the report does not depend on the thread
// count. Every problem is a finding, never an exception: only a folder that is missing or holds
// no shard-NNNNNN.tar throws ov9d::Error.
ShardCheckReport check_shards(const std::string& folder, const ShardCheckOptions& options = {});

// "checked 3 shards, 2,500 samples, 22,500 members: 0 errors, 0 warnings".
std::string shard_summary_line(const ShardCheckReport& report);

// check's JSON report (dataset_check.h's to_json) with "shards", "samples" and "members" in
// place of the dataset counts; "dataset" is the folder.
Json to_json(const ShardCheckReport& report, int max_per_check = 0);

}  // namespace ov9d
