// libFuzzer target: any JSON as a shard's RLE mask gives a mask or an ov9d::Error, and a mask
// that decodes encodes back to runs that decode to the same pixels.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/shard/mask_rle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const ov9d::MaskRle rle =
            ov9d::mask_rle_from_json(ov9d::parse_json(text, "fuzz.json"), "fuzz.json");
        // Keep decoding cheap: the size is the caller's to bound, not the parser's.
        if (std::uint64_t(rle.width) * std::uint64_t(rle.height) > (1u << 22)) return 0;
        const ov9d::MaskImage mask = ov9d::decode_mask_rle(rle, "fuzz.json");
        const ov9d::MaskImage again =
            ov9d::decode_mask_rle(ov9d::encode_mask_rle(mask), "again.json");
        if (again.pixels != mask.pixels) __builtin_trap();
    } catch (const ov9d::Error&) {
    }
    return 0;
}
