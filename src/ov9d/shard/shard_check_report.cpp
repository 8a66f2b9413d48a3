// Presenting a shard check: the summary line and the JSON report, in check's formats.
#include "ov9d/shard/shard_check.h"

namespace ov9d {
namespace {

// "22,500": shard folders count samples in the thousands to millions.
std::string with_thousands(long long n) {
    const std::string digits = std::to_string(n < 0 ? -n : n);
    std::string text;
    for (size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) text += ',';
        text += digits[i];
    }
    return (n < 0 ? "-" : "") + text;
}

std::string counted(long long n, const char* one, const char* many) {
    return with_thousands(n) + " " + (n == 1 ? one : many);
}

}  // namespace

std::string shard_summary_line(const ShardCheckReport& r) {
    return "checked " + counted(r.shards, "shard", "shards") + ", " +
           counted(r.samples, "sample", "samples") + ", " +
           counted(r.members, "member", "members") + ": " + counted(r.errors, "error", "errors") +
           ", " + counted(r.warnings, "warning", "warnings");
}

Json to_json(const ShardCheckReport& report, int max_per_check) {
    Json json = to_json(static_cast<const CheckReport&>(report), max_per_check);
    for (const char* key : {"scenes", "images", "instances", "models", "nocs_pixels"})
        json.erase(key);
    json["shards"] = report.shards;
    json["samples"] = report.samples;
    json["members"] = report.members;
    return json;
}

}  // namespace ov9d
