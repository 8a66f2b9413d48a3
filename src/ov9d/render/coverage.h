// Which pixels can see anything at all: the union of the projected bounding boxes of a frame's
// instances (and, on request, rectangle lights), with a one-pixel margin. Everything outside is
// known to see only the background, so no ray needs to be traced there.
#pragma once

#include <cstdint>
#include <vector>

#include "ov9d/core/camera.h"
#include "ov9d/render/frame_scene.h"

namespace ov9d {

// W×H, 1 where a pixel's footprint may meet an instance (or a light); everything if a box
// reaches behind the camera.
std::vector<std::uint8_t> projected_coverage(const FrameScene& scene, const Camera& camera,
                                             bool include_lights);

}  // namespace ov9d
