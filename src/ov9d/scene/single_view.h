// One view of a single-object dataset, drawn from its recipe: where the camera stands, the
// lights, the sky and the background. A pure function of (seed, object, view), so any view can
// be redrawn alone, in any order, on any machine. Everything is in the world frame, which is the
// object's model frame (mm, origin at the bbox centre).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/scene/single_recipe.h"

namespace ov9d {

struct ViewLight {
    LightType type = LightType::Rect;
    Vec3 position_world = Vec3::Zero();  // point: where it is; rect: its corner
    // Rect: the two edges (mm); edge_u × edge_v points at the object, the side that emits.
    Vec3 edge_u_world = Vec3::Zero(), edge_v_world = Vec3::Zero();
    // Rect: radiance; point: intensity (radiance-equivalent at 1 mm, the surface sees it / d²).
    Vec3 emission = Vec3::Zero();
};

struct SingleView {
    int view = 0;
    RigidTransform cam_from_world;
    std::vector<ViewLight> lights;
    Vec3 sky_radiance = Vec3::Zero();  // constant environment, when the recipe has no maps
    int environment_map = -1;          // index into the sorted maps, or −1
    double environment_strength = 1.0;
    double environment_rotation_rad = 0.0;  // about `up`
    Vec3 background_color = Vec3::Zero();   // constant: the colour; ground: the plane's albedo
    int background_image = -1;              // index into the sorted images, or −1
    Vec2 background_crop01 = Vec2::Zero();  // where the crop sits in the image scaled to cover
};

// The key of an object's views: a hash of its name (FNV-1a), so an object's views do not
// depend on where it sits in the object set, and `--only NAME` renders the same bytes.
std::uint64_t object_key(std::string_view name);

// Draws view `view` of an object whose bbox diagonal is `diagonal_mm`. `environment_maps` and
// `background_images` are the number of files found in the recipe's folders (0 when none).
// Camera distance is uniform in recipe.distance × diagonal, directions area-uniform within the
// elevation limits, the optical axis through the object's centre, then rolled.
SingleView sample_single_view(const SingleRecipe& recipe, double diagonal_mm, std::uint64_t seed,
                              std::uint64_t object_key, int view, int environment_maps = 0,
                              int background_images = 0);

}  // namespace ov9d
