// Texture lookups: bilinear filtering between texel centres, repeat / clamp / mirror wrapping.
// UVs follow Mesh's convention: (0, 0) is the top-left corner of the image as decoded.
#pragma once

#include <Eigen/Core>

#include "ov9d/mesh/mesh.h"

namespace ov9d {

// The texel values in [0, 1] (no colour decoding), 4 channels (grey fills RGB, alpha 1 when
// missing), wrapping as the texture says.
Eigen::Vector4f texture_bilinear(const Texture& tex, const Eigen::Vector2f& uv);

// Base colour: sRGB-decoded to linear before filtering (filtering encoded values would darken
// edges); alpha stays linear.
Eigen::Vector4f texture_bilinear_srgb(const Texture& tex, const Eigen::Vector2f& uv);

}  // namespace ov9d
