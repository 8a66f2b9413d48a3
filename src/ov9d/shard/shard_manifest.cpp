#include "ov9d/shard/shard_manifest.h"

#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/shard/shard_folder.h"

namespace ov9d {

Json shard_manifest(const ShardSettings& s) {
    Json m = {
        {"format", "ov9d-shards-1"},
        {"samples", sample_kind_name(s.samples)},
        {"split", s.split},
        {"splits", s.splits.empty() ? "" : std::filesystem::path(s.splits).filename().string()},
        {"max_count", s.max_count},
        {"max_bytes", s.max_bytes},
        {"shuffle_seed", s.order.seed ? Json(*s.order.seed) : Json(nullptr)},
        {"shuffle_window", s.order.window_images}};
    if (s.samples == SampleKind::Instance)
        m["crop"] = {{"out_size", s.crop.out_size},
                     {"side_scale", s.crop.side_scale},
                     {"max_side", s.crop.max_side},
                     {"min_visib_fract", s.crop.min_visib_fract},
                     {"min_box_px", s.crop.min_box_px}};
    return m;
}

void check_or_start_manifest(const std::string& folder, const Json& manifest) {
    const std::string path = shards_json_path(folder);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        Json started = manifest;
        started["status"] = "writing";
        write_bop_json(path, started);
        return;
    }
    const Json found = read_json(path);
    if (!found.is_object()) throw Error(path, "not a shards.json object");
    for (const auto& [key, value] : manifest.items()) {
        const auto it = found.find(key);
        if (it == found.end() || *it != value)
            throw Error(path, "the shards here were made with " + key + " = " +
                                  (it == found.end() ? std::string("(none)") : it->dump()) +
                                  ", this run asks for " + value.dump() +
                                  "; use another --out or remove the folder");
    }
}

void complete_manifest(const std::string& folder, const Json& manifest, int shards,
                       long long samples) {
    Json done = manifest;
    done["status"] = "complete";
    done["shards"] = shards;
    done["samples_total"] = samples;
    write_bop_json(shards_json_path(folder), done);
}

}  // namespace ov9d
