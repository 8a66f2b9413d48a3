// Real datasets for the shard tests, rendered once per test process by the ov9d CLI from the
// bundled example objects: single-object scenes (160×120, PNG RGB, NOCS) and two multi-object
// scenes (several instances an image, some occluded), so the shards carry real image files,
// real masks and real annotations.
#pragma once

#include <string>
#include <vector>

#include "ov9d/shard/tar_shard_reader.h"

namespace ov9d::test {

// The datasets' roots (rendered on first use; the process's temp folder holds them).
const std::string& single_dataset();  // 4 objects × 6 views, train/<name>_000
const std::string& multi_dataset();   // 2 scenes × 3 captures, train/00000{0,1}

// Every member of every shard in `folder`, in shard then archive order.
struct ShardMemberRecord {
    int shard = 0;
    TarMember member;
};
std::vector<ShardMemberRecord> all_shard_members(const std::string& folder);

// shard-*.tar file names in `folder`, sorted.
std::vector<std::string> shard_files(const std::string& folder);

}  // namespace ov9d::test
