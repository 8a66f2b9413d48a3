// A multi-object dataset (the multi-object half of OO3D-9D, BOP's train_pbr way): per scene,
// 5–20 objects of a set dropped collision-free into a room and settled by physics, then seen by
// a few cameras aimed at them; each capture one BOP frame with RGB, depth, masks, NOCS and 9D
// ground truth of every object that stayed in the room. Through the dataset session, so it
// claims, resumes and refuses as `render single` does; every choice keyed by (seed, scene,
// capture), so a capture renders alone as in the full run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ov9d/generate/single_dataset.h"
#include "ov9d/scene/multi_recipe.h"

namespace ov9d {

struct MultiDatasetJob {
    std::string objects;      // object set: objectset.json, a folder holding one, or a tree
    std::string distractors;  // a second set, never annotated; "" = the recipe's (or none)
    MultiRecipe recipe;       // --scenes and --seed already applied
    std::string out;
    std::string annotations;  // symmetry annotation folder; "" = none
    int scene_begin = 0;      // scenes [scene_begin, scene_end)
    int scene_end = -1;       // −1: recipe.scenes
    bool strict = false;      // a broken mesh stops the run instead of being skipped
    bool force = false;
    int threads = 0;                // 0: all cores
    int contact_sheet_scenes = 10;  // scenes in contact_sheet.png (a row each); 0 = none
    int physics_retries = 3;        // scenes whose physics explodes are dropped again this often
    // Only this unit's slice of the scenes above, into a folder of its own (work_unit.h).
    std::optional<UnitSpec> unit;
};

struct MultiDatasetReport {
    int scenes = 0;         // selected
    int scene_folders = 0;  // BOP scene folders written
    int frames_total = 0;   // captures of the selected scenes
    int frames_rendered = 0;
    int frames_reused = 0;
    int frames_rescaled = 0;  // with a depth_scale above the recipe's
    std::int64_t dropped_samples = 0;
    int physics_retries = 0;      // scenes simulated again (exploded) …
    int objects_left_room = 0;    // … and objects that left the room (not annotated)
    int scenes_still_moving = 0;  // not at rest at the recipe's max_time_s: used as they stood
    int objects_reused = 0;       // scenes that drew with replacement (the set was too small) …
    int object_set_size = 0;      // … from a set this large …
    int most_objects_drawn = 0;   // … for a scene of this many objects at most
    std::vector<std::pair<std::string, std::string>> broken;  // name, error: skipped
    StageSeconds seconds;      // load, gt (camera checks included), rgb, write
    int scenes_simulated = 0;  // scenes with frames to render (physics ran for them)
    double physics_s = 0;      // placement and settling, summed over those scenes
    double wall_s = 0;
    std::string contact_sheet;
};

// The job's partition into `units` units: each unit's scenes and frames.
std::vector<UnitPart> plan_multi_units(const MultiDatasetJob& job, int units);

// Renders the job; progress (captures) on stderr. Throws ov9d::Error on bad input (a broken
// object only when strict), a refused output folder, a scene no camera of the recipe can see
// (naming the scene and the constraint), or a failed write (only whole files remain).
MultiDatasetReport render_multi_dataset(const MultiDatasetJob& job);

}  // namespace ov9d
