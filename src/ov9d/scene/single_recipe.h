// The recipe of a single-object dataset (scenes/oo3d9d_single.json): how many views of each
// object, where the cameras stand, the lights, the background and the render settings. Every
// randomised quantity is a range here; scenes/README.md documents each key.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "ov9d/core/camera.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/scene/recipe_fields.h"

namespace ov9d {

enum class LightType { Rect, Point };
enum class BackgroundType { Environment, Constant, Images, Ground };

struct LightsRecipe {
    Range count{1, 3};  // integers, both ends included
    LightType type = LightType::Rect;
    Range distance{3, 6};         // × bbox diagonal, from the object's centre
    Range elevation_deg{15, 80};  // about `up`, area-uniform; azimuth uniform
    Range size{0.5, 1.5};         // rect side × bbox diagonal
    Range power{0.2, 0.8};        // irradiance at the object's centre; 1 exposes a white face
    ColorRange color{{0.85, 0.85, 0.85}, {1, 1, 1}};  // linear RGB
};

struct EnvironmentRecipe {
    Range radiance{0.1, 0.4};  // constant grey sky, when no maps
    std::string maps_folder;   // lat-long HDR/EXR maps, one per view at random; "" = none
    Range map_strength{0.5, 1.5};
};

struct BackgroundRecipe {
    BackgroundType type = BackgroundType::Constant;
    ColorRange color{{0, 0, 0}, {1, 1, 1}};  // constant: the colour; ground: the plane's albedo
    std::string images_folder;               // images: one image per view at random
};

// The camera and the render settings (spp, max_depth, clamp_indirect, depth_scale, rgb, seed)
// come from ImageRecipe.
struct SingleRecipe : ImageRecipe {
    std::string source;  // the recipe file, for messages
    std::string split = "train";
    int views = 1000;            // per object
    int views_per_scene = 1000;  // scene folder <name>_<part> holds views [part·n, part·n + n)
    // The model frame's up (OmniObject3D: +y), as the recipe gives it (kept unnormalised so
    // that to_json gives back the recipe's own numbers; normalising is not idempotent in
    // floating point). Use up_unit().
    Vec3 up = Vec3::UnitY();
    Vec3 up_unit() const { return up.normalized(); }
    Range distance{3, 5};          // × bbox diagonal, camera to the object's centre
    Range elevation_deg{-90, 90};  // above the plane orthogonal to `up`, area-uniform
    Range roll_deg{0, 0};          // about the optical axis
    LightsRecipe lights;
    EnvironmentRecipe environment;
    BackgroundRecipe background;
};

// Parses and validates a recipe: unknown keys, wrong types and out-of-range values (views < 1,
// distance ≤ 0, lo > hi, …) throw ov9d::Error naming `source` and the key. Missing keys take
// the defaults above. Relative folders are resolved against the recipe's folder.
SingleRecipe parse_single_recipe(const Json& json, const std::string& source);
SingleRecipe read_single_recipe(const std::string& path);

// The recipe as JSON with every default filled in, folders absolute: two recipes that render
// the same bytes give the same JSON (`source` is left out).
Json to_json(const SingleRecipe& recipe);

}  // namespace ov9d
