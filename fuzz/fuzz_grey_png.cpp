// libFuzzer target: any bytes given to the fast mask PNG decoder give an image of the size its
// header says, "not this kind" (nullopt), or an ov9d::Error; never a crash or a read past the
// buffer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/io/grey_png.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        const auto image = ov9d::decode_grey8_png(bytes, "fuzz.png");
        if (image && image->pixels.size() != size_t(image->width) * size_t(image->height))
            __builtin_trap();
    } catch (const ov9d::Error&) {
    }
    return 0;
}
