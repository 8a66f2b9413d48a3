#include "ov9d/shard/shard_check.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <tbb/parallel_for.h>

#include "ov9d/core/error.h"
#include "ov9d/io/dataset.h"
#include "ov9d/shard/shard_check_detail.h"
#include "ov9d/shard/shard_folder.h"
#include "ov9d/shard/shard_sample.h"
#include "ov9d/shard/tar_shard_writer.h"

namespace ov9d {

namespace fs = std::filesystem;
using shard_check_detail::FileFindings;
using shard_check_detail::KeyShards;
using shard_check_detail::SampleRecord;
using shard_check_detail::ShardContents;

namespace shard_check_detail {

void FileFindings::add(Severity severity, std::string check, std::string message) {
    Finding f;
    f.severity = severity;
    f.check = std::move(check);
    f.file = file_;
    f.scene = scene_;
    f.message = std::move(message);
    items_.push_back(std::move(f));
}

int sample_suffix_index(const std::string& suffix) {
    if (suffix.size() > 4 && suffix.compare(0, 4, "rgb.") == 0) return 0;
    for (size_t i = 1; i < kSampleSuffixOrder.size(); ++i)
        if (suffix == kSampleSuffixOrder[i]) return int(i);
    return -1;
}

}  // namespace shard_check_detail

namespace {

bool is_shard_like_name(const std::string& name) {
    return name.size() > 10 && name.compare(0, 6, "shard-") == 0 &&
           name.compare(name.size() - 4, 4, ".tar") == 0;
}

// What the folder's listing says: the shards by index, and findings about the other names.
struct FolderListing {
    std::vector<int> shards;  // sorted
    std::vector<Finding> findings;
};

Finding folder_finding(Severity severity, std::string check, std::string file,
                       std::string message) {
    Finding f;
    f.severity = severity;
    f.check = std::move(check);
    f.file = std::move(file);
    f.message = std::move(message);
    return f;
}

// ov9d shard numbers its shards from 0 without gaps: one finding per gap, at its first number.
void add_gap_findings(const std::string& folder, FolderListing* listing) {
    int expected = 0;
    for (int index : listing->shards) {
        if (index != expected)
            listing->findings.push_back(
                folder_finding(Severity::Error, "shard_files",
                               (fs::path(folder) / shard_file_name(expected)).string(),
                               "missing, but " + shard_file_name(index) +
                                   " exists (ov9d shard numbers its shards from 0 without gaps)"));
        expected = index + 1;
    }
}

FolderListing list_folder(const std::string& folder) {
    FolderListing listing;
    std::vector<std::string> names;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());  // directory order is the file system's
    for (const std::string& name : names) {
        const std::string path = (fs::path(folder) / name).string();
        int index = 0;
        if (parse_shard_file_name(name, &index)) {
            listing.shards.push_back(index);
        } else if (is_tar_shard_temp_name(name)) {
            listing.findings.push_back(folder_finding(
                Severity::Warning, "temporary", path,
                "a killed ov9d shard run's unfinished shard; running the same command again "
                "removes it and finishes the folder"));
        } else if (is_shard_like_name(name)) {
            listing.findings.push_back(folder_finding(
                Severity::Warning, "shard_files", path,
                "not a shard name ov9d shard writes (shard-NNNNNN.tar, 6 or more digits); not "
                "checked"));
        }
    }
    std::sort(listing.shards.begin(), listing.shards.end());
    add_gap_findings(folder, &listing);
    return listing;
}

// Each sample has the members every sample of the folder must have.
void check_required_members(const SampleRecord& sample, std::uint32_t required,
                            FileFindings* findings) {
    const std::uint32_t missing = required & ~sample.suffixes;
    if (!missing || sample.cut_off) return;
    std::string names;
    for (size_t i = 0; i < kSampleSuffixOrder.size(); ++i)
        if (missing & (1u << i))
            names += (names.empty() ? "" : ", ") +
                     (i == 0 ? std::string("rgb (.jpg or .png)") : kSampleSuffixOrder[i]);
    findings->error("members", "sample " + sample.key + " has no " + names);
}

std::uint32_t required_mask(const std::vector<ShardContents>& shards) {
    bool with_nocs = false;  // as the folder's first sample
    for (const ShardContents& shard : shards)
        if (!shard.samples.empty()) {
            const int nocs = shard_check_detail::sample_suffix_index("nocs.png");
            with_nocs = shard.samples.front().suffixes & (1u << nocs);
            break;
        }
    std::uint32_t mask = 0;
    for (const std::string& suffix : required_sample_suffixes(with_nocs))
        mask |= 1u << shard_check_detail::sample_suffix_index(suffix == "rgb" ? "rgb.png" : suffix);
    return mask;
}

// Across shards: each key in one shard only, and every sample with the members it needs.
// Returns the keys found, in shard order, each with its (first) shard.
std::vector<std::pair<std::string, int>> check_keys(const std::vector<int>& indices,
                                                    const std::vector<ShardContents>& contents,
                                                    std::vector<FileFindings>* findings,
                                                    KeyShards* found) {
    const std::uint32_t required = required_mask(contents);
    std::vector<std::pair<std::string, int>> ordered;
    for (size_t s = 0; s < contents.size(); ++s)
        for (const SampleRecord& sample : contents[s].samples) {
            check_required_members(sample, required, &(*findings)[s]);
            const auto [it, fresh] = found->emplace(sample.key, indices[s]);
            if (fresh)
                ordered.emplace_back(sample.key, indices[s]);
            else
                (*findings)[s].error("duplicate_key", "sample " + sample.key + " is also in " +
                                                          shard_file_name(it->second));
        }
    return ordered;
}

// shards.json, then key_to_shard.json (whose absence an unfinished run explains).
std::vector<Finding> check_folder_files(const std::string& folder, const std::vector<int>& indices,
                                        const std::vector<ShardContents>& contents,
                                        const KeyShards& found,
                                        const std::vector<std::pair<std::string, int>>& ordered) {
    std::set<int> damaged;
    long long samples = 0;
    for (size_t s = 0; s < contents.size(); ++s) {
        if (!contents[s].readable) damaged.insert(indices[s]);
        samples += (long long)contents[s].samples.size();
    }
    FileFindings manifest(shards_json_path(folder), "");
    const bool unfinished = shard_check_detail::check_shards_json(
        manifest.file(), int(indices.size()), damaged.empty() ? samples : -1, &manifest);
    FileFindings keys(key_to_shard_path(folder), "");
    shard_check_detail::check_key_to_shard(keys.file(), found, ordered, damaged, unfinished, &keys);
    std::vector<Finding> all = std::move(manifest.items());
    for (Finding& f : keys.items()) all.push_back(std::move(f));
    return all;
}

void count_findings(CheckReport* report) {
    for (const Finding& f : report->findings) {
        if (f.severity == Severity::Error) ++report->errors;
        if (f.severity == Severity::Warning) ++report->warnings;
        if (f.severity == Severity::Info) ++report->infos;
    }
}

}  // namespace

bool is_shard_folder(const std::string& folder) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec) || is_bop_dataset(folder)) return false;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
        if (is_shard_like_name(e.path().filename().string())) return true;
    return false;
}

ShardCheckReport check_shards(const std::string& folder, const ShardCheckOptions& options) {
    std::error_code ec;
    if (!fs::exists(folder, ec)) throw Error(folder, "does not exist");
    if (!fs::is_directory(folder, ec)) throw Error(folder, "is not a folder");
    FolderListing listing = list_folder(folder);
    if (listing.shards.empty())
        throw Error(folder, "holds no shard (shard-000000.tar …): not a folder of ov9d shard");

    // One task per shard; each has its own findings, merged in shard order afterwards.
    const std::vector<int>& indices = listing.shards;
    std::vector<FileFindings> findings;
    for (int index : indices)
        findings.emplace_back((fs::path(folder) / shard_file_name(index)).string(),
                              shard_file_name(index));
    std::vector<ShardContents> contents(indices.size());
    if (options.on_phase) options.on_phase("shards", indices.size());
    tbb::parallel_for(size_t(0), indices.size(), [&](size_t s) {
        contents[s] = shard_check_detail::check_shard(findings[s].file(), &findings[s]);
        if (options.on_item) options.on_item();
    });

    KeyShards found;
    const auto ordered = check_keys(indices, contents, &findings, &found);
    ShardCheckReport report;
    report.root = folder;
    report.shards = int(indices.size());
    for (const ShardContents& c : contents) {
        report.samples += (long long)c.samples.size();
        report.members += c.members;
    }
    report.findings = std::move(listing.findings);
    for (Finding& f : check_folder_files(folder, indices, contents, found, ordered))
        report.findings.push_back(std::move(f));
    for (FileFindings& list : findings)
        for (Finding& f : list.items()) report.findings.push_back(std::move(f));
    std::stable_sort(report.findings.begin(), report.findings.end(), finding_less);
    count_findings(&report);
    return report;
}

}  // namespace ov9d
