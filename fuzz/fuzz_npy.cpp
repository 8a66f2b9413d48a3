// libFuzzer target: any bytes as a .npy NOCS prediction give an array or an ov9d::Error, and an
// array that parses is written back to the same values.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/io/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        const ov9d::NpyArray a = ov9d::parse_npy(bytes, "fuzz.npy");
        std::size_t count = 1;
        for (std::size_t d : a.shape) count *= d;
        if (count != a.data.size()) __builtin_trap();
        const ov9d::NpyArray back = ov9d::parse_npy(ov9d::npy_bytes(a.shape, a.data), "back.npy");
        if (back.shape != a.shape || back.data.size() != a.data.size() ||
            (!a.data.empty() &&
             std::memcmp(back.data.data(), a.data.data(), a.data.size() * sizeof(float)) != 0))
            __builtin_trap();
    } catch (const ov9d::Error&) {
    }
    return 0;
}
