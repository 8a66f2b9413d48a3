#include "ov9d/render/color.h"

namespace ov9d {

const std::array<float, 256> kSrgb8ToLinear = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = srgb_to_linear(i / 255.0f);
    return t;
}();

}  // namespace ov9d
