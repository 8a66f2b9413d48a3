// The shard folder's own files, key_to_shard.json and shards.json, against what the shards hold.
// A loader trusts key_to_shard.json to find a sample, and shards.json says whether the run that
// wrote the folder finished.
#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/shard/shard_check_detail.h"
#include "ov9d/shard/shard_sample.h"

namespace ov9d::shard_check_detail {
namespace {

constexpr size_t kExamples = 5;  // keys named in one finding

// Examples of one kind of key_to_shard problem, and how many there are.
struct Tally {
    std::vector<std::string> examples;
    size_t count = 0;
    void add(std::string example) {
        if (count++ < kExamples) examples.push_back(std::move(example));
    }
};

std::string keys_phrase(size_t n) {
    return std::to_string(n) + (n == 1 ? " key" : " keys");
}

// The file's value of a key as a shard index, or -1 when it is none.
long long shard_index_of(const Json& value) {
    if (!value.is_number_integer()) return -1;
    const long long v = value.get<long long>();
    return v >= 0 && v <= (1LL << 30) ? v : -1;
}

// Messages whose subject is the file: "key_to_shard.json: lacks 2 keys of the shards: …".
void report_key_tallies(const Tally& missing, const Tally& extra, const Tally& wrong,
                        const Tally& malformed, FileFindings* findings) {
    auto report = [&](const Tally& tally, const std::string& verb, const std::string& what) {
        if (tally.count)
            findings->error("key_to_shard", verb + " " + keys_phrase(tally.count) + " " + what +
                                                ": " + first_few(tally.examples, tally.count));
    };
    report(missing, "lacks", "of the shards");
    report(extra, "has", "naming no sample of the shards");
    report(wrong, "maps", "to the wrong shard");
    report(malformed, "maps", "to no shard index (a non-negative integer)");
}

}  // namespace

std::string first_few(const std::vector<std::string>& items, size_t total) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
    if (total > items.size()) text += ", … (" + std::to_string(total) + " in all)";
    return text;
}

void check_key_to_shard(const std::string& path, const KeyShards& found,
                        const std::vector<std::pair<std::string, int>>& ordered,
                        const std::set<int>& damaged, bool run_unfinished, FileFindings* findings) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return findings->error("key_to_shard",
                               run_unfinished ? "missing: shards.json says the run did not "
                                                "finish (ov9d shard writes this file last)"
                                              : "missing: a loader finds no sample by its key");
    Json map;
    try {
        map = read_json(path);
    } catch (const Error& e) {
        return findings->error("key_to_shard", e.reason());
    }
    if (!map.is_object())
        return findings->error("key_to_shard", "must be an object {key: shard index, …}");
    Tally missing, extra, wrong, malformed;
    for (const auto& [key, value] : map.items()) {
        const long long index = shard_index_of(value);
        if (index < 0) {
            malformed.add(key + " → " + value.dump());
            continue;
        }
        const auto it = found.find(key);
        if (it == found.end()) {
            if (!damaged.count(int(index))) extra.add(key + " → " + std::to_string(index));
        } else if (it->second != index) {
            wrong.add(key + " → " + std::to_string(index) + ", is in " +
                      shard_file_name(it->second));
        }
    }
    for (const auto& [key, shard] : ordered)
        if (!map.contains(key)) missing.add(key + " (in " + shard_file_name(shard) + ")");
    report_key_tallies(missing, extra, wrong, malformed, findings);
}

bool check_shards_json(const std::string& path, int shards, long long samples,
                       FileFindings* findings) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        // Other tools' shard folders have none; ov9d shard writes it before the first shard.
        findings->warning("shards_json",
                          "missing: not a folder ov9d shard wrote, so its "
                          "settings and counts cannot be checked");
        return false;
    }
    Json manifest;
    try {
        manifest = read_json(path);
    } catch (const Error& e) {
        findings->error("shards_json", e.reason());
        return false;
    }
    const Json* status =
        manifest.is_object() && manifest.contains("status") ? &manifest.at("status") : nullptr;
    if (status && *status == "writing") {
        findings->warning("shards_json",
                          "\"status\" is \"writing\": the run that wrote the "
                          "folder did not finish; run the same ov9d shard "
                          "command again to complete it");
        return true;
    }
    if (!status || *status != "complete") {
        findings->error("shards_json", "\"status\" is " + (status ? status->dump() : "absent") +
                                           ", not \"complete\"");
        return false;
    }
    auto check_count = [&](const char* name, long long actual, const char* what) {
        const Json* v = manifest.contains(name) ? &manifest.at(name) : nullptr;
        if (!v || !v->is_number_integer() || v->get<long long>() != actual)
            findings->error("shards_json", std::string("\"") + name + "\" is " +
                                               (v ? v->dump() : "absent") + ", the folder holds " +
                                               std::to_string(actual) + " " + what);
    };
    check_count("shards", shards, "shards");
    if (samples >= 0) check_count("samples_total", samples, "samples");
    return false;
}

}  // namespace ov9d::shard_check_detail
