#include "ov9d/render/color.h"

#include <array>

namespace ov9d {

float srgb8_to_linear(std::uint8_t v) {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[i] = srgb_to_linear(i / 255.0f);
        return t;
    }();
    return table[v];
}

}  // namespace ov9d
