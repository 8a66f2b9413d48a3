// What one view of a single-object dataset renders: the object alone at the world origin (world
// = its model frame), seen by the view's camera, lit by the view's lights and sky, in front of
// the recipe's background — as the renderer's FrameSetup, camera and settings.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ov9d/generate/asset_folders.h"
#include "ov9d/mesh/model.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/render/shape_bvh.h"
#include "ov9d/scene/single_recipe.h"
#include "ov9d/scene/single_view.h"

namespace ov9d {

// The folders a recipe draws from (either may be absent).
struct RecipeAssets {
    std::unique_ptr<EnvironmentMaps> maps;
    std::unique_ptr<BackgroundImages> images;
};

// Holds the scenery the setup points to (ground plane, environment, background pixels), so it
// stays where the setup's pointers say: neither copied nor moved.
class SingleFrame {
  public:
    SingleFrame(const EmbreeDevice& device, const SingleRecipe& recipe, const ObjectInfo& info,
                const ShapeBvh& shape, std::uint64_t object_key, int view,
                const RecipeAssets& assets);
    SingleFrame(const SingleFrame&) = delete;
    SingleFrame& operator=(const SingleFrame&) = delete;

    const FrameSetup& setup() const { return setup_; }
    const Camera& camera() const { return camera_; }  // its cam_from_world is the view's
    const RenderSettings& settings() const { return settings_; }

  private:
    void add_lights(const SingleView& view);
    void set_background(const SingleRecipe& recipe, const SingleView& view,
                        const RecipeAssets& assets);

    Camera camera_;
    RenderSettings settings_;
    std::optional<Mesh> ground_;
    std::optional<ShapeBvh> ground_shape_;
    std::optional<Environment> environment_;
    std::vector<Rgb> background_pixels_;
    FrameSetup setup_;
};

}  // namespace ov9d
