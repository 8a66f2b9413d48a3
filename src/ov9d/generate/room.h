// The room of a multi-object scene as the renderer's meshes, in the world frame (z up, the floor
// at z = 0 centred on the origin, mm): the floor and four walls of the recipe's room under one
// texture, and the emissive ceiling panel that lights it from above.
#pragma once

#include <string>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"
#include "ov9d/scene/multi_recipe.h"
#include "ov9d/scene/multi_scene.h"

namespace ov9d {

// The floor and the four walls (wall_height_mm high on the floor's edges), two triangles each,
// wound so that their normals face the inside; one Lambertian material with `texture` as its
// base colour, repeated every room.texture_tile_mm on every face (u along the face, v down the
// walls and towards −y on the floor, so images stand upright on the walls).
Mesh room_mesh(const RoomRecipe& room, Texture texture);

// The ceiling light: a square of ceiling.size_mm centred ceiling.height_mm above the origin,
// facing down (the renderer's emissive meshes emit from both sides, as Cycles' do), black, of
// emission `radiance` (CeilingLight::radiance()).
Mesh ceiling_light_mesh(const CeilingLightRecipe& ceiling, const Vec3& radiance);

// The scene's room texture: image `choice.image` of `folder_images` (the recipe folder's image
// files, sorted: list_image_files in generate/asset_folders.h), or the procedural one. Throws
// ov9d::Error naming the file if it does not decode, or if the index is outside the list.
Texture room_texture(const RoomTexture& choice, const std::vector<std::string>& folder_images);

}  // namespace ov9d
