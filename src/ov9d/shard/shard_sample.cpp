#include "ov9d/shard/shard_sample.h"

#include <cstdio>

#include "ov9d/shard/tar_shard_writer.h"

namespace ov9d {

const std::vector<std::string> kSampleSuffixOrder = {"rgb",       "depth.png",       "nocs.png",
                                                     "mask.json", "mask_visib.json", "camera.json",
                                                     "gt.json",   "gt_info.json",    "gt9d.json"};

std::uint64_t ShardSample::tar_bytes() const {
    std::uint64_t bytes = 0;
    for (const ShardMember& m : members) bytes += tar_member_bytes(m.bytes.size());
    return bytes;
}

std::vector<std::string> required_sample_suffixes(bool with_nocs) {
    std::vector<std::string> suffixes;
    for (const std::string& s : kSampleSuffixOrder)
        if (with_nocs || s != "nocs.png") suffixes.push_back(s);
    return suffixes;
}

std::string shard_file_name(int shard_index) {
    char name[32];
    std::snprintf(name, sizeof name, "shard-%06d.tar", shard_index);
    return name;
}

bool parse_shard_file_name(const std::string& name, int* shard_index) {
    constexpr size_t kPrefix = 6, kSuffix = 4;  // "shard-", ".tar"
    if (name.size() < kPrefix + 6 + kSuffix || name.compare(0, kPrefix, "shard-") != 0 ||
        name.compare(name.size() - kSuffix, kSuffix, ".tar") != 0)
        return false;
    const std::string digits = name.substr(kPrefix, name.size() - kPrefix - kSuffix);
    if (digits.size() > 9) return false;
    for (char c : digits)
        if (c < '0' || c > '9') return false;
    *shard_index = std::stoi(digits);
    return shard_file_name(*shard_index) == name;  // one spelling per index
}

}  // namespace ov9d
