// 8-bit sRGB images for the equal-quality comparison: both renderers' frames end up as 8-bit
// sRGB (Cycles writes PNG; ov9d's RgbImage::srgb8()), and the error is measured there.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ov9d/render/path_tracer.h"

namespace ov9d::bench {

struct Srgb8Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  // 3 channels interleaved, row 0 at the top
};

// 8-bit levels kept as floats: the mean of two images without rounding it back to 8 bits (which
// would bias it by a quarter level towards the brighter one).
struct LevelImage {
    int width = 0;
    int height = 0;
    std::vector<float> levels;  // 3 channels interleaved, as Srgb8Image::rgb
};

Srgb8Image to_srgb8(const RgbImage& img);
// Reads the first three channels of an 8-bit image (PNG); throws ov9d::Error naming the file.
Srgb8Image read_srgb8(const std::string& path);
// A string attribute of the file's metadata ("" if absent), e.g. Cycles' render time.
std::string read_image_attribute(const std::string& path, const std::string& name);
void write_png(const std::string& path, const Srgb8Image& img);

// Root mean square difference over every pixel and channel, in 8-bit levels (0..255).
double rmse_levels(const Srgb8Image& a, const Srgb8Image& b);
double rmse_levels(const Srgb8Image& a, const LevelImage& b);
// Their mean, per pixel and channel.
LevelImage mean_image(const Srgb8Image& a, const Srgb8Image& b);
// Mean over every pixel and channel, in 8-bit levels: a check that two frames are lit alike.
double mean_level(const Srgb8Image& img);
// a | b | their difference per pixel (mean over channels, ×gain): red where a is brighter, blue
// where b is, black where they agree: where two references disagree, at a glance.
Srgb8Image beside_with_difference(const Srgb8Image& a, const Srgb8Image& b, double gain);

}  // namespace ov9d::bench
