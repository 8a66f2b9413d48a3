// Colour helpers: linear RGB as floats, sRGB transfer functions.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace ov9d {

using Rgb = Eigen::Vector3f;  // linear

inline float luminance(const Rgb& c) {
    return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z();
}

inline float srgb_to_linear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
inline float linear_to_srgb(float v) {
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}
// d linear_to_srgb / d linear, in double (adaptive sampling weighs variances with it).
inline double srgb_encode_slope(double v) {
    return v <= 0.0031308 ? 12.92 : (1.055 / 2.4) * std::pow(v, 1.0 / 2.4 - 1.0);
}
// 8-bit sRGB of a linear value: clamped, rounded.
inline std::uint8_t encode_srgb8(float linear) {
    if (!(linear > 0.0f)) return 0;  // also NaN → 0
    if (linear >= 1.0f) return 255;
    return static_cast<std::uint8_t>(std::lround(linear_to_srgb(linear) * 255.0f));
}
// Decoded 8-bit sRGB, by table: inline and filled before main, as every texel lookup of a base
// colour decodes three of these.
extern const std::array<float, 256> kSrgb8ToLinear;
inline float srgb8_to_linear(std::uint8_t v) {
    return kSrgb8ToLinear[v];
}

}  // namespace ov9d
