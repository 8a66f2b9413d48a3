// A multi-object capture's camera, drawn until it passes the recipe's rules.
#pragma once

#include <cstdint>

#include "ov9d/core/camera.h"
#include "ov9d/generate/settled_scene.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/scene/multi_recipe.h"

namespace ov9d {

// Capture `capture`'s camera: attempts 0, 1, … of sample_capture until one passes the recipe's
// rules (nothing nearer than min_obstacle_distance_mm, enough targets visible enough), judged on
// the ground truth it sees. Throws ov9d::Error naming the scene, the capture and the rules when
// none of max_attempts does.
Camera accepted_capture_camera(const EmbreeDevice& device, const MultiRecipe& recipe,
                               const SettledScene& scene, std::uint64_t seed, int scene_index,
                               int capture);

}  // namespace ov9d
