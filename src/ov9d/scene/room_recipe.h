// The room a multi-object scene stands in (the recipe's `room` keys, scenes/README.md): a square
// floor and four walls, as BlenderProc's BOP-challenge scripts build it, with one texture per
// scene, from a folder of images or made procedurally. World frame: z up, the floor at z = 0,
// its centre at the origin, mm (scene/multi_scene.h).
#pragma once

#include <string>
#include <vector>

#include "ov9d/io/bop_json.h"
#include "ov9d/io/json_reader.h"
#include "ov9d/scene/recipe_fields.h"

namespace ov9d {

enum class ProceduralKind { Checker, Noise, Tiles, Wood };

const char* procedural_kind_name(ProceduralKind kind);  // "checker", "noise", "tiles", "wood"

// Procedural textures, when the recipe names no folder of images. Each period is counted per
// side of the texture, whole, so the pattern repeats seamlessly across the room.
struct ProceduralRecipe {
    std::vector<ProceduralKind> kinds{ProceduralKind::Checker, ProceduralKind::Noise,
                                      ProceduralKind::Tiles, ProceduralKind::Wood};
    int size_px = 512;  // side; checker and tiles take the largest multiple of their period
    ColorRange color{{0.05, 0.05, 0.05}, {0.8, 0.8, 0.8}};  // both colours, linear RGB
    Range checker_squares{2, 8};                            // even whole numbers
    Range noise_cells{2, 8};           // lattice cells of the coarsest of 4 octaves
    Range tile_count{2, 6};            // tiles
    Range grout_fraction{0.02, 0.08};  // grout width / tile pitch
    Range wood_rings{8, 32};           // grain lines
    Range wood_turbulence{0.5, 3};     // noise displacement of the grain, in line spacings
};

struct RoomRecipe {
    // BlenderProc: Blender's 2 m plane primitive scaled by 2, walls the same planes stood up on
    // the floor's edges.
    double floor_size_mm = 4000;    // square, centred on the origin
    double wall_height_mm = 4000;   // four walls on its edges
    double texture_tile_mm = 1000;  // one repeat of the texture on floor and walls
    std::string textures_folder;    // images, one per scene at random; "" = procedural
    ProceduralRecipe procedural;

    double half_size_mm() const { return 0.5 * floor_size_mm; }
};

RoomRecipe read_room_recipe(JsonReader o, const std::string& source);
Json to_json(const RoomRecipe& room);

}  // namespace ov9d
