#include "ov9d/generate/image_render_settings.h"

namespace ov9d {

RenderSettings render_settings_of(const ImageRecipe& recipe) {
    RenderSettings settings;
    settings.spp = recipe.spp;
    settings.max_depth = recipe.max_depth;
    settings.clamp_indirect = float(recipe.clamp_indirect);
    settings.filter =
        PixelFilter(parse_pixel_filter_kind(recipe.pixel_filter), recipe.pixel_filter_width);
    settings.adaptive.noise_threshold = recipe.noise_threshold;
    settings.adaptive.min_spp = recipe.adaptive_min_spp;
    settings.adaptive.error =
        recipe.adaptive_error == "frame" ? AdaptiveError::Frame : AdaptiveError::Pixel;
    settings.seed = recipe.seed;
    return settings;
}

}  // namespace ov9d
