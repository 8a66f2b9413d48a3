// One scene of a multi-object dataset, drawn from its recipe: which objects stand in it, their
// surfaces, the room's texture, the lights; each object's starting pose per placement attempt;
// each capture's camera per attempt. Pure functions of (seed, scene index, slot or capture,
// attempt), each with its own stream (docs/conventions.md, "Randomness"), so any of them can be
// drawn again alone, in any order, on any machine.
//
// World frame: z up (BlenderProc's, Blender's), the floor at z = 0, the origin at the floor's
// centre, mm.
#pragma once

#include <cstdint>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/scene/multi_recipe.h"

namespace ov9d {

// A procedural texture, all it takes to make its texels (generate/procedural_texture.h).
struct ProceduralTextureParams {
    ProceduralKind kind = ProceduralKind::Checker;
    int size_px = 512;
    Vec3 color_a = Vec3::Constant(0.2), color_b = Vec3::Constant(0.6);  // linear RGB
    // Per side of the texture, whole: checker squares (even), noise cells, tiles, grain lines.
    int period = 4;
    double grout_fraction = 0;  // tiles: grout width / tile pitch
    double turbulence = 0;      // wood: noise displacement of the grain, in line spacings
    std::uint64_t noise_seed = 0;
};

// The room's texture: image `image` of the recipe's folder (sorted names), or, with no folder,
// the procedural one.
struct RoomTexture {
    int image = -1;
    ProceduralTextureParams procedural;

    bool from_folder() const { return image >= 0; }
};

// An object slot's surface, overriding its mesh's material (base colour and texture stay):
// Blender's Principled BSDF roughness, and its "Specular", a dielectric F0 of 0.08 · specular.
struct SlotMaterial {
    double roughness = 1;
    double specular = 0.5;
};

struct CeilingLight {
    double strength = 0;
    Vec3 color = Vec3::Ones();
    Vec3 radiance() const { return strength * color; }  // Cycles' emission: strength · colour
};

struct ScenePointLight {
    Vec3 position_world = Vec3::Zero();
    Vec3 color = Vec3::Ones();
    // Radiance-equivalent at 1 mm (render/lights.h): Blender's power / 4π W/sr, in mm².
    Vec3 intensity = Vec3::Zero();
};

struct MultiScene {
    int scene_index = 0;
    // Indices into the object set: slots 0 … n − 1. Then the distractors', into their set:
    // slots n … n + m − 1. Drawn in rounds, each round a random permutation of its whole set,
    // the last one cut short: an object appears once at most, unless the set is smaller than
    // the count drawn (then `…_with_replacement`, and each object ⌊k / size⌋ or ⌈k / size⌉
    // times).
    std::vector<int> objects;
    std::vector<int> distractors;
    bool objects_with_replacement = false;
    bool distractors_with_replacement = false;
    std::vector<SlotMaterial> materials;  // by slot
    RoomTexture room_texture;
    CeilingLight ceiling;
    ScenePointLight point_light;

    int slot_count() const { return int(objects.size() + distractors.size()); }
};

// Draws scene `scene_index`. The set sizes are the number of objects the caller loaded (the
// draw of the objects depends on them, nothing else does); `room_images` the number of images
// in room.textures (0 when the recipe names no folder). Throws ov9d::Error naming the recipe if
// the object set is empty, distractors are drawn from an empty set, or the recipe's texture
// folder holds no images.
MultiScene sample_multi_scene(const MultiRecipe& recipe, int object_count_in_set,
                              int distractor_count_in_set, std::uint64_t seed, int scene_index,
                              int room_images = 0);

// The starting pose of slot `object_slot` (model origin = bbox centre) at placement attempt
// `attempt`: a rotation uniform over SO(3), a position uniform in the placement box (its
// corners drawn first, as BlenderProc does). For the physics stage's collision-free placement,
// which draws attempts 0, 1, … until the object collides with nothing placed before it (room
// included).
RigidTransform sample_initial_pose(const MultiRecipe& recipe, std::uint64_t seed, int scene_index,
                                   int object_slot, int attempt);

struct CaptureDraw {
    int capture = 0, attempt = 0;
    int poi_index = -1;  // into the points of interest: the one looked at
    Vec3 poi_world = Vec3::Zero();
    Vec3 shell_center_world = Vec3::Zero();  // the origin, or the POI
    double radius_mm = 0, elevation_deg = 0, azimuth_deg = 0, roll_deg = 0;  // about the centre
    Vec3 eye_world = Vec3::Zero();
    RigidTransform cam_from_world;  // OpenCV's camera, optical axis through the POI
};

// Capture `capture`'s camera at attempt `attempt`: a point of the recipe's shell about the
// origin or the POI, looking at the POI with the world's z up in the image, then rolled about
// the optical axis. `points_of_interest_world` are the targets' bbox centres after physics
// (distractors left out, as BlenderProc does). Throws ov9d::Error if there are none.
CaptureDraw sample_capture(const MultiRecipe& recipe, std::uint64_t seed, int scene_index,
                           int capture, int attempt,
                           const std::vector<Vec3>& points_of_interest_world);

// The recipe's rules for a drawn camera, on what the caller measured in its view: the nearest
// object surface along any view ray (mm; infinity when none) and each target's visible
// fraction (visib_fract).
bool capture_accepted(const CapturesRecipe& captures, double nearest_object_mm,
                      const std::vector<double>& target_visib_fractions);

}  // namespace ov9d
