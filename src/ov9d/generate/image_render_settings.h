// The path tracer's settings a recipe's image keys set, the same for every kind of dataset.
#pragma once

#include "ov9d/render/path_tracer.h"
#include "ov9d/scene/recipe_fields.h"

namespace ov9d {

// spp, max depth, indirect clamp, pixel filter, adaptive sampling and seed; the caller adds the
// frame key and whether lights are seen by the camera.
RenderSettings render_settings_of(const ImageRecipe& recipe);

}  // namespace ov9d
