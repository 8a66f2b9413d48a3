// NOCS maps on disk: 16-bit 3-channel PNG (round(nocs · 65535), RGB = xyz, 0 where no object is
// visible) as OO3D-9D stores them, and on request float EXR (exact, 0 where none, never NaN).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ov9d/io/bop_images.h"

namespace ov9d {

// A NOCS map in memory, as the renderer makes it.
struct NocsMap {
    int width = 0;
    int height = 0;
    std::vector<Eigen::Vector3f> nocs;  // width × height, row-major; meaningful where visible
    std::vector<std::uint8_t> visible;  // width × height, non-zero where an object is visible
};

using NocsPngImage = Image<std::uint16_t>;  // 3 channels, interleaved xyz

// round(clamp(nocs, 0, 1) · 65535) per channel where visible, 0 elsewhere (and for non-finite
// values). Throws ov9d::Error (file "") if the sizes disagree.
NocsPngImage nocs_to_png_values(const NocsMap& map);
// value / 65535; visible where any channel is non-zero (a visible NOCS of exactly (0, 0, 0),
// the bbox's min corner, cannot be told from "none" in this format).
NocsMap nocs_from_png_values(const NocsPngImage& png);

// A NOCS map as estimators read it: full-frame, 3 floats per pixel (xyz in [0, 1]), (0, 0, 0)
// where the map says "no object" (the PNG convention). Predictions may hold NaN.
using NocsImage = Image<float>;

// A 16-bit NOCS PNG's values as floats (value / 65535; 0 stays "none").
NocsImage nocs_image_from_png(const NocsPngImage& png);

void write_nocs_png(const std::string& path, const NocsMap& map);  // atomic
NocsPngImage read_nocs_png(const std::string& path);               // 3-channel 16-bit PNG

// Float32 RGB, lossless (zip); 0 where not visible. Visible where any channel is non-zero.
void write_nocs_exr(const std::string& path, const NocsMap& map);  // atomic
NocsMap read_nocs_exr(const std::string& path);

}  // namespace ov9d
