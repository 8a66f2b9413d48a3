// 8-bit sRGB colour images on disk: PNG (lossless) or JPEG (quality 95, as BOP's and OO3D-9D's
// renders ship them), chosen by the file's extension.
#pragma once

#include <cstdint>
#include <string>

#include "ov9d/io/bop_images.h"

namespace ov9d {

using Rgb8Image = Image<std::uint8_t>;  // 3 channels, interleaved, sRGB-encoded

enum class RgbFormat { Png, Jpeg };

// "png" → Png; "jpg" or "jpeg" → Jpeg; anything else throws ov9d::Error (file "").
RgbFormat parse_rgb_format(const std::string& name);
// ".png" or ".jpg": the extension BOP datasets use.
const char* rgb_extension(RgbFormat format);
// By the path's extension (.png, .jpg, .jpeg, any case); throws ov9d::Error naming `path`.
RgbFormat rgb_format_of_path(const std::string& path);

// Writes a 3-channel image atomically, in the format its extension names; JPEG at quality 95.
void write_rgb_image(const std::string& path, const Rgb8Image& rgb);
// Decodes a PNG or JPEG into 3 channels of 8 bits; throws ov9d::Error naming `path`.
Rgb8Image read_rgb_image(const std::string& path);

}  // namespace ov9d
