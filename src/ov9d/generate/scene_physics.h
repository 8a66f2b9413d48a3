// A scene's objects dropped into its room and settled: collision-free start poses drawn from the
// recipe, then the physics stage; what stays in the room is what the captures show.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ov9d/generate/settled_scene.h"
#include "ov9d/scene/multi_recipe.h"
#include "ov9d/scene/multi_scene.h"

namespace ov9d {

struct SceneSettling {
    std::vector<PlacedObject> objects;   // those that stayed in the room, in slot order
    std::vector<std::string> left_room;  // names of those that did not (not annotated)
    std::vector<std::string> skipped;    // no collision shape (left out of the scene)
    bool exploded = false;               // physics blew up: draw the scene again
    bool at_rest = false;
    double simulated_s = 0;
};

// `slot_objects` are the draw's slots (targets, then distractors), nullptr for a broken mesh
// (left out). Start poses come from sample_initial_pose(recipe, seed, scene_index, slot, …).
// Throws ov9d::Error naming the scene when an object finds no free start pose.
SceneSettling settle_scene(const MultiRecipe& recipe, std::uint64_t seed, int scene_index,
                           const MultiScene& draw,
                           const std::vector<const LoadedObject*>& slot_objects);

}  // namespace ov9d
