// One sample's member contents: what a loader would trip over (JSON that does not parse, a
// mask of another size than the image, one instance more in gt9d.json than in gt.json), found
// here instead, with the sample's key.
#include <map>
#include <optional>
#include <utility>

#include "ov9d/core/error.h"
#include "ov9d/shard/mask_rle.h"
#include "ov9d/shard/shard_check_detail.h"

namespace ov9d::shard_check_detail {
namespace {

// camera.json's image size bounds: beyond, decoding a mask of that size is not worth the memory.
constexpr int kMaxSide = 1 << 16;
constexpr std::uint64_t kMaxDecodedPixels = std::uint64_t(1) << 28;

struct ImageSize {
    int width = 0, height = 0;
};

// A sample's members by suffix: the JSON ones parsed (absent when missing or broken), the
// images' bytes.
struct SampleParts {
    std::map<std::string, Json> json;                // "camera.json" → …
    std::map<std::string, const TarMember*> images;  // "rgb.jpg", "depth.png", "nocs.png" → …
};

SampleParts parse_parts(const std::string& key, const std::vector<TarMember>& members,
                        FileFindings* findings) {
    SampleParts parts;
    for (const TarMember& m : members) {
        const std::string suffix = m.name.substr(key.size() + 1);
        const int index = sample_suffix_index(suffix);
        if (index < 0) continue;
        if (suffix.size() < 5 || suffix.compare(suffix.size() - 5, 5, ".json") != 0) {
            parts.images.emplace(suffix, &m);
            continue;
        }
        try {
            parts.json.emplace(suffix, parse_json(m.bytes, m.name));
        } catch (const Error& e) {
            findings->error("json", "sample " + key + ": " + suffix + ": " + e.reason());
        }
    }
    return parts;
}

// camera.json's "width" and "height", or nullopt (with a finding when they are wrong).
std::optional<ImageSize> camera_size(const std::string& key, const SampleParts& parts,
                                     FileFindings* findings) {
    const auto it = parts.json.find("camera.json");
    if (it == parts.json.end()) return std::nullopt;
    const Json& camera = it->second;
    auto side = [&](const char* name) -> int {
        if (!camera.is_object() || !camera.contains(name)) return 0;
        const Json& v = camera.at(name);
        return v.is_number_integer() && v.get<long long>() >= 1 && v.get<long long>() <= kMaxSide
                   ? v.get<int>()
                   : 0;
    };
    const ImageSize size{side("width"), side("height")};
    if (size.width == 0 || size.height == 0) {
        findings->error("json", "sample " + key +
                                    ": camera.json needs \"width\" and \"height\", integers in "
                                    "1 … 65536 (the image size)");
        return std::nullopt;
    }
    return size;
}

// gt.json, gt_info.json and gt9d.json: lists, of one length.
std::optional<size_t> instance_count(const std::string& key, const SampleParts& parts,
                                     FileFindings* findings) {
    std::optional<size_t> gt;
    for (const char* suffix : {"gt.json", "gt_info.json", "gt9d.json"}) {
        const auto it = parts.json.find(suffix);
        if (it == parts.json.end()) continue;
        if (!it->second.is_array()) {
            findings->error("json", "sample " + key + ": " + suffix +
                                        " must be a list, one entry per instance");
            continue;
        }
        const size_t n = it->second.size();
        if (!gt) {
            if (std::string(suffix) == "gt.json") gt = n;
            continue;
        }
        if (n != *gt)
            findings->error("instances", "sample " + key + ": " + suffix + " has " +
                                             std::to_string(n) + " entries, gt.json " +
                                             std::to_string(*gt));
    }
    return gt;
}

// One RLE entry of mask.json / mask_visib.json.
void check_mask_entry(const std::string& where, const Json& entry,
                      const std::optional<ImageSize>& camera, FileFindings* findings) {
    try {
        const MaskRle rle = mask_rle_from_json(entry, where);
        if (camera && (rle.height != camera->height || rle.width != camera->width)) {
            findings->error("rle", where + ": size [" + std::to_string(rle.height) + ", " +
                                       std::to_string(rle.width) + "] is not camera.json's [" +
                                       std::to_string(camera->height) + ", " +
                                       std::to_string(camera->width) + "] (height, width)");
            return;
        }
        if (std::uint64_t(rle.height) * std::uint64_t(rle.width) <= kMaxDecodedPixels)
            decode_mask_rle(rle, where);
    } catch (const Error& e) {
        findings->error("rle", where + ": " + e.reason());
    }
}

// A mask file: {gt index: RLE}, one entry per gt.json instance.
void check_masks(const std::string& key, const char* suffix, const SampleParts& parts,
                 const std::optional<ImageSize>& camera, const std::optional<size_t>& instances,
                 FileFindings* findings) {
    const auto it = parts.json.find(suffix);
    if (it == parts.json.end()) return;
    const std::string where = "sample " + key + ": " + suffix;
    if (!it->second.is_object())
        return findings->error("json", where + " must be an object {gt index: RLE}");
    std::string stray;  // the first key that is no gt index of gt.json
    for (const auto& [gt_index, entry] : it->second.items()) {
        check_mask_entry(where + " \"" + gt_index + "\"", entry, camera, findings);
        const bool digits = !gt_index.empty() && gt_index.size() < 10 &&
                            gt_index.find_first_not_of("0123456789") == std::string::npos &&
                            (gt_index == "0" || gt_index[0] != '0');
        if (instances && stray.empty() && (!digits || std::stoul(gt_index) >= *instances))
            stray = gt_index;
    }
    if (!instances) return;
    if (it->second.size() != *instances)
        findings->error("instances", where + " has " + std::to_string(it->second.size()) +
                                         " masks, gt.json " + std::to_string(*instances) +
                                         (*instances == 1 ? " instance" : " instances"));
    else if (!stray.empty())
        findings->error("instances", where + " has a mask \"" + stray +
                                         "\" that is no gt index of gt.json (0 … " +
                                         std::to_string(*instances - 1) + ")");
}

// The images' headers against camera.json; depth and NOCS are 16-bit PNGs, never JPEG.
void check_image_sizes(const std::string& key, const SampleParts& parts,
                       const std::optional<ImageSize>& camera, FileFindings* findings) {
    for (const auto& [suffix, member] : parts.images) {
        int width = 0, height = 0;
        const std::string format = image_header_size(member->bytes, &width, &height);
        const bool rgb = suffix.compare(0, 4, "rgb.") == 0;
        // Another tool's rgb.<ext> of a format without a header parser here: not judged.
        if (format.empty() && rgb && suffix != "rgb.png" && suffix != "rgb.jpg" &&
            suffix != "rgb.jpeg")
            continue;
        if (format.empty() || (!rgb && format != "png")) {
            findings->error("image_size", "sample " + key + ": " + suffix + " is not a " +
                                              (rgb ? "PNG or JPEG" : "PNG") +
                                              " (no header with its size)");
            continue;
        }
        if (camera && (width != camera->width || height != camera->height))
            findings->error("image_size", "sample " + key + ": " + suffix + " is " +
                                              std::to_string(width) + " × " +
                                              std::to_string(height) + ", camera.json says " +
                                              std::to_string(camera->width) + " × " +
                                              std::to_string(camera->height));
    }
}

}  // namespace

void check_sample_contents(const std::string& key, const std::vector<TarMember>& members,
                           FileFindings* findings) {
    const SampleParts parts = parse_parts(key, members, findings);
    const std::optional<ImageSize> camera = camera_size(key, parts, findings);
    const std::optional<size_t> instances = instance_count(key, parts, findings);
    check_masks(key, "mask.json", parts, camera, instances, findings);
    check_masks(key, "mask_visib.json", parts, camera, instances, findings);
    check_image_sizes(key, parts, camera, findings);
}

}  // namespace ov9d::shard_check_detail
