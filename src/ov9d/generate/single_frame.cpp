#include "ov9d/generate/single_frame.h"

#include "ov9d/core/rng.h"
#include "ov9d/generate/ground_plane.h"
#include "ov9d/generate/image_render_settings.h"

namespace ov9d {

SingleFrame::SingleFrame(const EmbreeDevice& device, const SingleRecipe& recipe,
                         const ObjectInfo& info, const ShapeBvh& shape, std::uint64_t object_key,
                         int view_index, const RecipeAssets& assets) {
    const SingleView view = sample_single_view(recipe, info.diagonal_mm(), recipe.seed, object_key,
                                               view_index, assets.maps ? assets.maps->size() : 0,
                                               assets.images ? assets.images->size() : 0);
    camera_ = recipe.camera;
    camera_.cam_from_world = view.cam_from_world;
    const RigidTransform& cam_from_world = view.cam_from_world;

    setup_.instances.push_back({&shape, cam_from_world, false});
    if (recipe.background.type == BackgroundType::Ground) {
        ground_.emplace(ground_plane(info, recipe.up_unit(), view.background_color));
        ground_shape_.emplace(device, *ground_);
        setup_.instances.push_back({&*ground_shape_, cam_from_world, true});
    }
    add_lights(view);
    if (view.environment_map >= 0)
        environment_.emplace(assets.maps->environment(
            view.environment_map, view.environment_strength, view.environment_rotation_rad,
            recipe.up_unit(), cam_from_world));
    else
        environment_.emplace(view.sky_radiance.cast<float>());
    setup_.environment = &*environment_;
    set_background(recipe, view, assets);

    settings_ = render_settings_of(recipe);
    settings_.frame_key = hash_keys({object_key, std::uint64_t(view_index)});
    settings_.lights_visible_to_camera = false;  // a dataset shows the object, not the studio
}

void SingleFrame::add_lights(const SingleView& view) {
    const RigidTransform& cam_from_world = view.cam_from_world;
    for (const ViewLight& light : view.lights) {
        if (light.type == LightType::Point) {
            setup_.point_lights.push_back(
                {cam_from_world * light.position_world, light.emission.cast<float>()});
        } else {
            RectLight rect;
            rect.corner = cam_from_world * light.position_world;
            rect.edge_u = cam_from_world.rotate(light.edge_u_world);
            rect.edge_v = cam_from_world.rotate(light.edge_v_world);
            rect.radiance = light.emission.cast<float>();
            setup_.rect_lights.push_back(rect);
        }
    }
}

void SingleFrame::set_background(const SingleRecipe& recipe, const SingleView& view,
                                 const RecipeAssets& assets) {
    switch (recipe.background.type) {
        case BackgroundType::Constant:
            setup_.background.kind = Background::Kind::Constant;
            setup_.background.color = view.background_color.cast<float>();
            break;
        case BackgroundType::Images:
            background_pixels_ = assets.images->frame_background(
                view.background_image, camera_.width, camera_.height, view.background_crop01);
            setup_.background.kind = Background::Kind::Image;
            setup_.background.image = &background_pixels_;
            break;
        case BackgroundType::Environment:
        case BackgroundType::Ground:
            setup_.background.kind = Background::Kind::Environment;
            break;
    }
}

}  // namespace ov9d
