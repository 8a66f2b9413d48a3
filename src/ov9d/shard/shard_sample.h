// A WebDataset sample: a key and its members, each a file of the tar named "<key>.<suffix>".
// bop_toolkit's BOP-webdataset members (rgb.jpg|png, depth.png, camera.json, gt.json,
// gt_info.json, mask.json, mask_visib.json) and ov9d's (nocs.png, gt9d.json), always in the
// order of kSampleSuffixOrder, so a sample's members are adjacent and in a fixed order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ov9d {

struct ShardMember {
    std::string suffix;  // "rgb.jpg", "depth.png", "gt9d.json", …
    std::string bytes;
};

struct ShardSample {
    std::string key;
    std::vector<ShardMember> members;

    // The bytes the sample takes in a tar shard (headers and padding included).
    std::uint64_t tar_bytes() const;
};

// Member suffixes in writing order; "rgb" stands for rgb.<ext> of any extension.
extern const std::vector<std::string> kSampleSuffixOrder;

// The members every sample of a shard folder must have (nocs.png only when the dataset has
// NOCS maps; rgb of any extension).
std::vector<std::string> required_sample_suffixes(bool with_nocs);

// "shard-000012.tar"; and whether a file name is one (any number of digits ≥ 6).
std::string shard_file_name(int shard_index);
bool parse_shard_file_name(const std::string& name, int* shard_index);

}  // namespace ov9d
