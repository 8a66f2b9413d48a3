// What the parts of check_shards share: the findings of one file, what one shard holds, and the
// checks of one shard, one sample and the folder's own files. Internal to shard_check*.cpp.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "ov9d/check/finding.h"
#include "ov9d/shard/tar_shard_reader.h"

namespace ov9d::shard_check_detail {

// Findings about one file (a shard, key_to_shard.json, …), all with that file and scene.
class FileFindings {
  public:
    FileFindings(std::string file, std::string scene)
        : file_(std::move(file)), scene_(std::move(scene)) {}

    void add(Severity severity, std::string check, std::string message);
    void error(std::string check, std::string message) {
        add(Severity::Error, std::move(check), std::move(message));
    }
    void warning(std::string check, std::string message) {
        add(Severity::Warning, std::move(check), std::move(message));
    }
    const std::string& file() const { return file_; }
    std::vector<Finding>& items() { return items_; }

  private:
    std::string file_, scene_;
    std::vector<Finding> items_;
};

// The index of a member suffix in kSampleSuffixOrder ("rgb.<any extension>" is "rgb"'s), or -1.
int sample_suffix_index(const std::string& suffix);

// One key of a shard, its members as a bit per kSampleSuffixOrder index.
struct SampleRecord {
    std::string key;
    std::uint32_t suffixes = 0;
    // The shard broke after this sample's last member read: the rest of its members may have
    // been cut off, which the tar finding already says.
    bool cut_off = false;
};

// What one shard holds, for the checks across shards.
struct ShardContents {
    bool readable = true;               // read to its end without a tar error
    std::vector<SampleRecord> samples;  // each key once, in order of its first member
    long long members = 0;              // sample members read
};

// Reads one shard to its end, checking its tar metadata, member names, each sample's members
// (adjacent, no unknown or repeated suffix, in order) and contents. Never throws.
ShardContents check_shard(const std::string& path, FileFindings* findings);

// The contents of one sample's members (all read, in archive order, names "<key>.<suffix>"):
// JSON parses, masks decode to camera.json's size, counts agree with gt.json, image headers.
void check_sample_contents(const std::string& key, const std::vector<TarMember>& members,
                           FileFindings* findings);

// Width and height from a PNG's IHDR or a JPEG's SOF; returns "png", "jpeg", or "" when the
// bytes are neither (or cut short).
std::string image_header_size(const std::string& bytes, int* width, int* height);

// The keys found, each with the shard it first appears in.
using KeyShards = std::unordered_map<std::string, int>;

// key_to_shard.json against the keys found (in `ordered`, in shard order). Keys the file puts
// in a shard in `damaged` (unreadable to its end) are not reported as extra: the tar finding
// says why they were not found.
void check_key_to_shard(const std::string& path, const KeyShards& found,
                        const std::vector<std::pair<std::string, int>>& ordered,
                        const std::set<int>& damaged, bool run_unfinished, FileFindings* findings);

// shards.json's status and counts against what was found (samples < 0: unknown, a shard was
// unreadable). Returns whether it says the run is unfinished ("writing").
bool check_shards_json(const std::string& path, int shards, long long samples,
                       FileFindings* findings);

// "a, b, c, … (12 in all)": the first few of a list, for messages.
std::string first_few(const std::vector<std::string>& items, size_t total);

}  // namespace ov9d::shard_check_detail
