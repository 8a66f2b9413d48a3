// Pictures of 9D poses, as the paper's figures show them: boxes and axes drawn over the RGB
// image, NOCS maps as colour images.
#pragma once

#include <vector>

#include "ov9d/core/pose9d.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"

namespace ov9d {

struct OverlayBox {
    Pose9D box;
    float color[3];  // the box's edges; its axes are drawn red, green, blue (x, y, z)
};

// Projects each box's 12 edges and 3 half-axes through K (docs/conventions.md's pixel convention)
// and draws them, 2 pixels wide; edges with an end behind the camera are left out.
void draw_boxes(Rgb8Image* image, const Mat3& K, const std::vector<OverlayBox>& boxes);

// NOCS (xyz in [0, 1]) as RGB, black where there is none.
Rgb8Image nocs_to_rgb8(const NocsImage& nocs);

// The NOCS a 9D pose implies for observed depth: (R⁻¹(p − t)) / ‖size‖ + 0.5 at each pixel of
// `mask` with depth, clamped to [0, 1]; added into *out (which is width × height × 3).
void add_pose_nocs(const DepthImage& depth, double depth_scale, const Mat3& K,
                   const MaskImage& mask, const Pose9D& pose, NocsImage* out);

}  // namespace ov9d
