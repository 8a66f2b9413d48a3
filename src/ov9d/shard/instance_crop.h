// The instance crop of `ov9d shard --samples instance`: a square window around an instance's
// visible box, resized to a fixed side, as OV9D's loader crops its inputs, with the intrinsics
// that go with it. All coordinates are continuous pixel coordinates (docs/conventions.md,
// "Depth and pixels"): pixel (u, v) covers [u, u+1) × [v, v+1).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "ov9d/core/transform.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_scene.h"

namespace ov9d {

struct InstanceCropSettings {
    int out_size = 480;            // output side, pixels
    double side_scale = 1.5;       // crop side = side_scale × max(w, h) of bbox_visib ...
    double max_side = 480;         // ... capped at this (source pixels)
    double min_visib_fract = 0.2;  // skip instances with visib_fract <= this
    int min_box_px = 50;           // skip instances whose bbox_visib's longer side is < this
};

// Throws ov9d::Error (file "") unless out_size, side_scale and max_side are positive and finite
// and min_box_px is not negative.
void check_instance_crop_settings(const InstanceCropSettings& settings);

// A square window of the source image in continuous pixel coordinates: [x0, x0+side) ×
// [y0, y0+side). It may reach past the image's borders; what lies outside crops to 0.
struct CropBox {
    double x0 = 0, y0 = 0, side = 0;
};

// The window centred on bbox_visib [x, y, w, h] (bop_toolkit's: w = max − min, so the visible
// pixels cover [x, x+w+1) and the centre is x + (w+1)/2, the point OV9D's x + w/2 names in
// OpenCV's integer-centred pixels), side min(side_scale × max(w, h), max_side). OV9D truncates
// centre and side to integers; this does not, and the box is recorded as it is. Throws
// ov9d::Error for a box with a negative or all-zero size (an instance that is not visible).
CropBox instance_crop_box(const std::array<int, 4>& bbox_visib,
                          const InstanceCropSettings& settings);

// Why an instance is skipped, or "" when it is kept: "not visible" (bbox_visib of −1),
// "visib_fract 0.15 <= 0.2", "box 40 px < 50 px" (the longer side of bbox_visib).
std::string instance_crop_skip_reason(const SceneGtInfo& info,
                                      const InstanceCropSettings& settings);

// The intrinsics of the crop resized to out_size: a point that projects to (u, v) in the source
// projects to ((u − x0)·k, (v − y0)·k), k = out_size / side.
Mat3 cropped_intrinsics(const Mat3& K, const CropBox& box, int out_size);

// Resampling, out_size × out_size with the source's channel count. Output pixel (i, j)'s centre
// maps to the source point p = (x0 + (i + 0.5)/k, y0 + (j + 0.5)/k); where p lies outside the
// source image ([0, width) × [0, height)) the output is 0 in every channel. Throws ov9d::Error
// for a non-positive out_size or side, or pixels that do not match width × height × channels.
//
// Bilinear (colour, any channel count): interpolates between the four pixel centres around p,
// clamped to the edge pixels for p within half a pixel of the border. Weights are quantised to
// 1/2048 and the result is rounded to nearest, halves up.
Image<std::uint8_t> crop_bilinear(const Image<std::uint8_t>& src, const CropBox& box, int out_size);
// Nearest (depth, NOCS, masks: values that must not be blended): the source pixel that holds
// p, (floor(p.x), floor(p.y)).
Image<std::uint16_t> crop_nearest(const Image<std::uint16_t>& src, const CropBox& box,
                                  int out_size);
Image<std::uint8_t> crop_nearest(const Image<std::uint8_t>& src, const CropBox& box, int out_size);

}  // namespace ov9d
