// shards.json: what a shard folder was made from and with which settings, written before the
// first shard ("status": "writing") and completed with the counts at the end. A rerun with other
// settings is refused rather than mixed into the same folder.
#pragma once

#include <string>

#include "ov9d/io/bop_json.h"
#include "ov9d/shard/shard_dataset.h"

namespace ov9d {

// The settings that decide the shards' bytes (not the dataset's path, not the thread count).
Json shard_manifest(const ShardSettings& settings);

// Writes shards.json when the folder has none; otherwise throws ov9d::Error naming it when its
// settings differ from `manifest` (saying which).
void check_or_start_manifest(const std::string& folder, const Json& manifest);

// Rewrites shards.json with "status": "complete" and the shard and sample counts.
void complete_manifest(const std::string& folder, const Json& manifest, int shards,
                       long long samples);

}  // namespace ov9d
