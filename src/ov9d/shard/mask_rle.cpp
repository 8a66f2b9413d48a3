#include "ov9d/shard/mask_rle.h"

#include <cstdint>

#include "ov9d/core/error.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

MaskRle encode_mask_rle(const MaskImage& mask) {
    MaskRle rle{mask.height, mask.width, {}};
    if (mask.width <= 0 || mask.height <= 0) return rle;
    bool run_value = false;
    std::uint32_t run = 0;
    for (int x = 0; x < mask.width; ++x) {
        for (int y = 0; y < mask.height; ++y) {
            const bool set = mask.at(x, y, 0) != 0;
            if (set != run_value) {
                rle.counts.push_back(run);  // a leading 0 when the first pixel is set
                run_value = set;
                run = 0;
            }
            ++run;
        }
    }
    rle.counts.push_back(run);
    return rle;
}

MaskImage decode_mask_rle(const MaskRle& rle, const std::string& source) {
    if (rle.height < 0 || rle.width < 0) throw Error(source, "mask size must not be negative");
    MaskImage mask;
    mask.width = rle.width;
    mask.height = rle.height;
    const std::uint64_t total = std::uint64_t(rle.width) * std::uint64_t(rle.height);
    std::uint64_t sum = 0;
    for (std::uint32_t c : rle.counts) sum += c;
    if (sum != total)
        throw Error(source, "RLE counts add up to " + std::to_string(sum) + " pixels, its size " +
                                std::to_string(rle.height) + " x " + std::to_string(rle.width) +
                                " has " + std::to_string(total));
    mask.pixels.assign(total, 0);
    std::uint64_t index = 0;
    for (size_t i = 0; i < rle.counts.size(); ++i) {
        const std::uint8_t value = (i % 2 == 1) ? 255 : 0;
        for (std::uint32_t k = 0; k < rle.counts[i]; ++k, ++index) {
            if (value == 0) continue;
            // Column-major index → the row-major image.
            const std::uint64_t x = index / std::uint64_t(rle.height);
            const std::uint64_t y = index % std::uint64_t(rle.height);
            mask.pixels[y * std::uint64_t(rle.width) + x] = value;
        }
    }
    return mask;
}

Json to_json(const MaskRle& rle) {
    return Json{{"counts", rle.counts}, {"size", {rle.height, rle.width}}};
}

MaskRle mask_rle_from_json(const Json& json, const std::string& source) {
    JsonReader reader(json, source);
    reader.expect_object();
    const std::vector<int> size = reader.integers("size", 2);
    if (size[0] < 0 || size[1] < 0 || size[0] > (1 << 20) || size[1] > (1 << 20))
        reader.fail("size", "must be [height, width], each in 0 … 2^20");
    const Json& counts = reader.at("counts");
    if (counts.is_string())
        reader.fail("counts",
                    "is a compressed RLE string; bop_toolkit writes a list of run "
                    "lengths");
    if (!counts.is_array()) reader.fail("counts", "must be a list of run lengths");
    MaskRle rle{size[0], size[1], {}};
    rle.counts.reserve(counts.size());
    for (const Json& c : counts) {
        if (!c.is_number_unsigned() || c.get<std::uint64_t>() > UINT32_MAX)
            reader.fail("counts", "must hold non-negative integers below 2^32");
        rle.counts.push_back(c.get<std::uint32_t>());
    }
    reader.finish();
    return rle;
}

}  // namespace ov9d
