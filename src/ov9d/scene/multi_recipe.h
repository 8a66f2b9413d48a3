// The recipe of a multi-object dataset (scenes/oo3d9d_multi.json): OO3D-9D's scenes of 5–20
// objects dropped on the floor of a textured room, each captured 5 times, drawn the way
// BlenderProc's BOP-challenge scripts draw BOP's photorealistic training images (which the
// OV9D paper says it follows). Every randomised quantity is a range; scenes/README.md documents
// each key and where its default comes from. World frame: z up, floor at z = 0, origin at the
// floor's centre, mm (scene/multi_scene.h).
#pragma once

#include <cstdint>
#include <string>

#include "ov9d/io/bop_json.h"
#include "ov9d/scene/physics_recipe.h"
#include "ov9d/scene/recipe_fields.h"
#include "ov9d/scene/room_recipe.h"

namespace ov9d {

struct ObjectsRecipe {
    Range count{5, 20};  // objects of the set per scene, whole numbers (OO3D-9D)
};

// Objects that stand in the scene without annotations (BlenderProc: 2 each from 3 other BOP
// datasets), from a second object set.
struct DistractorsRecipe {
    std::string objects;  // an object set (folder or manifest); "" = none
    Range count{0, 0};
};

// Each object's surface, overriding its mesh's values (the base colour and texture stay):
// Blender's Principled BSDF inputs, as BlenderProc randomises them.
struct MaterialsRecipe {
    Range roughness{0, 1};
    Range specular{0, 1};  // Blender's "Specular": a dielectric's F0 = 0.08 · specular
};

// Where objects start before they are dropped: BlenderProc's sample_pose_func draws the box's
// corners first (per axis, each from its range), then the position uniform in that box, then a
// rotation uniform over SO(3). Positions are the model origin (bbox centre), world frame.
struct PlacementRecipe {
    std::array<Range, 3> min_mm{{{-300, -200}, {-300, -200}, {0, 0}}};
    std::array<Range, 3> max_mm{{{200, 300}, {200, 300}, {400, 600}}};
    int max_attempts = 1000;  // per object, before the scene is given up (sample_poses)
};

// A square emissive panel above the room, facing down (and up: emissive meshes are two-sided).
struct CeilingLightRecipe {
    double size_mm = 6000;     // Blender's 2 m plane scaled by 3
    double height_mm = 10000;  // its centre above the floor's
    Range strength{3, 6};      // Blender's emission strength: radiance = strength · colour
    ColorRange color{{0.5, 0.5, 0.5}, {1, 1, 1}};
};

// One point light on a shell about the origin.
struct PointLightRecipe {
    double power_w = 200;  // Blender's Watts: intensity = power / 4π per steradian (W·m² units)
    ShellRecipe shell;     // radius 1–1.5 m, elevation 5°–89°, BlenderProc's sampling
    ColorRange color{{0.5, 0.5, 0.5}, {1, 1, 1}};
};

struct SceneLightsRecipe {
    CeilingLightRecipe ceiling;
    PointLightRecipe point;
};

enum class ShellCenter { Origin, Poi };  // the camera shell's centre
enum class PoiChoice {
    // BlenderProc's compute_poi: of a random subset of the targets, the bbox centre nearest
    // the subset's mean centre.
    Central,
    Random,  // the bbox centre of one target at random
};

// The cameras of a scene, drawn per capture and attempt, then checked by the caller against
// the rules (capture_accepted in scene/multi_scene.h).
struct CapturesRecipe {
    int count = 5;                             // captures per scene (OO3D-9D: 5; BlenderProc: 25)
    ShellCenter center = ShellCenter::Origin;  // BlenderProc: the floor's centre
    PoiChoice poi = PoiChoice::Central;
    int poi_subset = 15;  // Central: targets in the subset (all of them when fewer)
    ShellRecipe shell{{440, 1420}, {5, 89}, ElevationSampling::BlenderProc};  // BlenderProc's hb
    Range roll_deg{-180, 180};              // about the optical axis
    double min_obstacle_distance_mm = 300;  // no object surface nearer, along any view ray
    int min_visible_objects = 1;            // at least this many targets with …
    double min_visible_fraction = 0.1;      // … at least this visib_fract (BOP's threshold)
    int max_attempts = 1000;                // per capture, before the scene is given up
};

// The camera and render settings (spp, max_depth, clamp_indirect, depth_scale, rgb, seed) come
// from ImageRecipe.
struct MultiRecipe : ImageRecipe {
    std::string source;  // the recipe file, for messages
    std::string split = "train";
    int scenes = 1000;
    // Images per scene folder, a multiple of captures.count (BOP's train_pbr: 1000; = count for
    // one folder per scene).
    int images_per_folder = 1000;
    ObjectsRecipe objects;
    DistractorsRecipe distractors;
    MaterialsRecipe materials;
    PlacementRecipe placement;
    PhysicsRecipe physics;
    RoomRecipe room;
    SceneLightsRecipe lights;
    CapturesRecipe captures;
};

// Parses and validates a recipe: unknown keys, wrong types and out-of-range values throw
// ov9d::Error naming `source` and the key's path. Missing keys take the defaults above.
// Relative folders and object sets are resolved against the recipe's folder.
MultiRecipe parse_multi_recipe(const Json& json, const std::string& source);
MultiRecipe read_multi_recipe(const std::string& path);

// The recipe as JSON with every default filled in, paths absolute: two recipes that render the
// same bytes give the same JSON (`source` is left out).
Json to_json(const MultiRecipe& recipe);

// Where capture `capture` of scene `scene_index` is stored: scene folder `folder` (BOP's
// train_pbr numbering), image `im_id` in it.
struct ImageSlot {
    int folder = 0;
    int im_id = 0;
};
ImageSlot image_slot(const MultiRecipe& recipe, int scene_index, int capture);

}  // namespace ov9d
