// The output folder of `ov9d shard`: shard-000000.tar …, key_to_shard.json (bop_toolkit's map of
// each key to its shard) and shards.json (the settings and, once complete, the counts).
#pragma once

#include <string>
#include <vector>

#include "ov9d/io/bop_json.h"

namespace ov9d {

// The number of finished shards: shard-000000.tar … shard-(n-1).tar. Throws ov9d::Error naming
// the folder when the numbers have a gap (a folder mixed by hand).
int count_finished_shards(const std::string& folder);

// Removes the temporaries a killed writer left (the caller holds the folder's lock).
void remove_shard_temporaries(const std::string& folder);

// The keys of a shard's samples in order (a member's key is its name up to the first dot).
// Throws ov9d::Error naming the shard when a key's members are not adjacent or the file is not
// exactly its members and the end blocks (a shard cut between two members reads as whole).
std::vector<std::string> shard_sample_keys(const std::string& shard_path);

// Writes key_to_shard.json ({"key": shard index, …} in shard order, one line as Python's
// json.dumps writes it) from the shards' own headers, streaming, atomically.
void write_key_to_shard(const std::string& folder, int shards);

std::string shards_json_path(const std::string& folder);
std::string key_to_shard_path(const std::string& folder);

}  // namespace ov9d
