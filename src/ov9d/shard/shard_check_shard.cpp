// One shard read to its end: its tar metadata, member names, and each sample's members as a
// WebDataset loader groups them (consecutive members of one key).
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "ov9d/core/error.h"
#include "ov9d/shard/shard_check_detail.h"
#include "ov9d/shard/shard_sample.h"
#include "ov9d/shard/tar_shard_writer.h"

namespace ov9d::shard_check_detail {
namespace {

// Members whose metadata is not what TarShardWriter writes. Other tools' shards are fine to
// read, so one warning per shard (with the first such member) rather than one per member.
class MetadataTally {
  public:
    void add(const TarMember& m) {
        if (m.regular_file && m.mode == 0444 && m.uid == 0 && m.gid == 0 && m.mtime == 0) return;
        if (count_++ > 0) return;
        first_ = m.name + " (" + (m.regular_file ? "regular file" : "not a regular file") +
                 ", mode " + octal(m.mode) + ", uid " + std::to_string(m.uid) + ", gid " +
                 std::to_string(m.gid) + ", mtime " + std::to_string(m.mtime) + ")";
    }
    void report(FileFindings* findings) const {
        if (count_ == 0) return;
        findings->warning("metadata", std::to_string(count_) +
                                          " members differ from the metadata ov9d shard writes "
                                          "(regular file, mode 0444, uid and gid 0, mtime 0); "
                                          "first: " +
                                          first_);
    }

  private:
    static std::string octal(int mode) {
        char text[16];
        std::snprintf(text, sizeof text, "0%o", unsigned(mode));
        return text;
    }
    long long count_ = 0;
    std::string first_;
};

// The run of consecutive members of one key, checked when the next key starts.
struct OpenSample {
    std::string key;
    std::vector<TarMember> members;
};

std::uint32_t suffix_mask(const OpenSample& sample) {
    std::uint32_t mask = 0;
    for (const TarMember& m : sample.members) {
        const int index = sample_suffix_index(m.name.substr(sample.key.size() + 1));
        if (index >= 0) mask |= 1u << index;
    }
    return mask;
}

// "rgb, depth.png, …, gt9d.json".
std::string suffix_order_text() {
    std::string text;
    for (const std::string& suffix : kSampleSuffixOrder)
        text += (text.empty() ? "" : ", ") + suffix;
    return text;
}

// Unknown and repeated suffixes, and the order of the known ones.
void check_member_list(const OpenSample& sample, FileFindings* findings) {
    std::map<int, std::string> seen;  // suffix index → the first member's suffix
    int last = -1;
    std::string last_suffix;
    bool order_reported = false;
    for (const TarMember& m : sample.members) {
        const std::string suffix = m.name.substr(sample.key.size() + 1);
        const int index = sample_suffix_index(suffix);
        if (index < 0) {
            findings->error("members", "sample " + sample.key + ": unknown member " + m.name +
                                           " (not a suffix ov9d shard writes)");
            continue;
        }
        const auto [it, fresh] = seen.emplace(index, suffix);
        if (!fresh) {
            findings->error("members", "sample " + sample.key + ": has " + it->second +
                                           " and then " + suffix + " again");
            continue;
        }
        if (index < last && !order_reported) {
            findings->error("member_order", "sample " + sample.key + ": " + suffix +
                                                " comes after " + last_suffix +
                                                "; ov9d shard writes " + suffix_order_text());
            order_reported = true;
        }
        if (index > last) {
            last = index;
            last_suffix = suffix;
        }
    }
}

// The samples of one shard as they close, each key once.
class ShardSamples {
  public:
    ShardSamples(ShardContents* contents, FileFindings* findings)
        : contents_(contents), findings_(findings) {}

    // Returns the sample's record.
    SampleRecord& close(const OpenSample& sample, const std::string& previous_key) {
        const std::uint32_t mask = suffix_mask(sample);
        const auto [it, fresh] = index_.emplace(sample.key, contents_->samples.size());
        SampleRecord* record = nullptr;
        if (fresh) {
            contents_->samples.push_back({sample.key, mask});
            record = &contents_->samples.back();
        } else {
            record = &contents_->samples[it->second];
            // The same member twice is a second sample of the key; members the first run
            // lacked are the rest of one sample, cut apart by another key's.
            if (record->suffixes & mask)
                findings_->error("duplicate_key",
                                 "sample " + sample.key + " appears twice in this shard");
            else
                findings_->error("adjacent",
                                 "the members of sample " + sample.key +
                                     " are not adjacent: " + sample.members.front().name +
                                     " comes after " + previous_key + "'s");
            record->suffixes |= mask;
        }
        check_member_list(sample, findings_);
        check_sample_contents(sample.key, sample.members, findings_);
        return *record;
    }

  private:
    ShardContents* contents_;
    FileFindings* findings_;
    std::unordered_map<std::string, size_t> index_;
};

// The last sample of a shard that broke: checked as far as it goes, its missing members not
// reported (the tar finding says why). Never throws: it runs after the shard's exception.
void close_cut_off(const OpenSample& sample, const std::string& previous_key,
                   ShardSamples* samples) {
    try {
        samples->close(sample, previous_key).cut_off = true;
    } catch (const std::exception&) {
        // Out of memory checking the rest: the tar finding is made.
    }
}

// Whether the file ends with tar's end-of-archive marker, two zero blocks. libarchive takes
// a tar cut short exactly between two members for a whole one; the missing marker tells.
bool ends_with_end_blocks(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::streamoff size = in ? std::streamoff(in.tellg()) : 0;
    if (size < std::streamoff(kTarEndBytes)) return false;
    std::string tail(kTarEndBytes, '\1');
    in.seekg(size - std::streamoff(kTarEndBytes));
    in.read(tail.data(), std::streamsize(tail.size()));
    return in && tail.find_first_not_of('\0') == std::string::npos;
}

// A member name that is no "<key>.<suffix>"; "" when it is one.
std::string name_problem(const std::string& name) {
    const size_t dot = name.find('.');
    if (dot == std::string::npos)
        return "member " + name +
               " has no suffix (a WebDataset loader cuts a name at its first "
               "dot into key and suffix)";
    if (dot == 0) return "member " + name + " has an empty key";
    if (dot + 1 == name.size()) return "member " + name + " has an empty suffix";
    return "";
}

}  // namespace

ShardContents check_shard(const std::string& path, FileFindings* findings) {
    ShardContents contents;
    ShardSamples samples(&contents, findings);
    MetadataTally metadata;
    std::optional<OpenSample> open;
    std::string previous_key;
    try {
        read_tar_members(path, true, [&](const TarMember& m) {
            metadata.add(m);
            if (!m.regular_file) return;  // a folder or link is no sample's member
            const std::string problem = name_problem(m.name);
            if (!problem.empty()) return findings->error("members", problem);
            const std::string key = m.name.substr(0, m.name.find('.'));
            if (open && open->key != key) {
                // Out of `open` first: a throw while closing must not close it twice.
                const OpenSample done = std::move(*open);
                open.reset();
                samples.close(done, previous_key);
                previous_key = done.key;
            }
            if (!open) open = OpenSample{key, {}};
            open->members.push_back(m);
            ++contents.members;
        });
        if (!ends_with_end_blocks(path))
            throw Error(path, "no end-of-archive blocks: cut short after member " +
                                  (open ? open->members.back().name : std::string("(none)")));
        if (open) {
            const OpenSample done = std::move(*open);
            open.reset();
            samples.close(done, previous_key);
        }
        if (contents.members == 0) findings->warning("tar", "holds no sample");
    } catch (const std::exception& e) {
        const Error* error = dynamic_cast<const Error*>(&e);
        findings->error("tar", "cannot be read to its end: " +
                                   (error ? error->reason() : std::string(e.what())));
        contents.readable = false;
        // The sample being read when the archive broke may be whole (the next member broke) or
        // cut off; its members so far are still worth checking.
        if (open) close_cut_off(*open, previous_key, &samples);
    }
    metadata.report(findings);
    return contents;
}

}  // namespace ov9d::shard_check_detail
