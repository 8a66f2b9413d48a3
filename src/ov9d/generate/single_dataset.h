// A single-object dataset (the single-object half of OO3D-9D): every object of a set, alone at
// the world origin in its model frame, seen from many cameras drawn from a recipe; each view one
// BOP frame with RGB, depth, masks, NOCS and 9D ground truth. Resumable and deterministic: a
// frame depends only on (seed, object name, view), and a killed run, run again, finishes
// without redoing finished frames and gives the bytes an uninterrupted run gives.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ov9d/generate/work_unit.h"
#include "ov9d/scene/single_recipe.h"

namespace ov9d {

struct SingleDatasetJob {
    std::string objects;            // object set: objectset.json, a folder holding one, or a tree
    SingleRecipe recipe;            // --views and --seed already applied
    std::string out;                // dataset root
    std::string annotations;        // symmetry annotation folder; "" = none
    std::vector<std::string> only;  // object names; empty = all
    int view_begin = 0;             // views [view_begin, view_end) of each object
    int view_end = -1;              // −1: recipe.views
    bool strict = false;            // a broken mesh stops the run instead of being skipped
    bool force = false;             // write into a folder made by another recipe or not by ov9d
    int threads = 0;                // 0: all cores
    int contact_sheet_views = 10;   // views per object in contact_sheet.png; 0 = none
    // Only this unit's slice of the frames above (objects in set order, each one's views in
    // order), into a folder of its own; `ov9d merge` assembles the units (work_unit.h).
    std::optional<UnitSpec> unit;
};

// Wall-clock seconds summed over frames (frames overlap in time, so these add to more than
// the run's wall time on several threads; their ratios are each stage's share).
struct StageSeconds {
    double load = 0;   // mesh import, canonicalisation, BVH
    double gt = 0;     // depth, masks, NOCS, counts
    double rgb = 0;    // path tracing
    double write = 0;  // encoding and writing images and records
};

struct SingleDatasetReport {
    int objects = 0;                                          // selected
    int objects_loaded = 0;                                   // had frames to render
    std::vector<std::pair<std::string, std::string>> broken;  // name, error: skipped
    int frames_total = 0;  // selected views of the objects that loaded
    int frames_rendered = 0;
    int frames_reused = 0;    // already done by an earlier run
    int frames_rescaled = 0;  // rendered with a depth_scale above the recipe's (far surfaces)
    // Radiance samples that were NaN or infinite (counted as black), and in how many frames.
    std::int64_t dropped_samples = 0;
    int frames_with_dropped = 0;
    int scenes = 0;
    StageSeconds seconds;
    double wall_s = 0;
    std::string contact_sheet;  // path, or "" when none was written
};

// One unit's part of a job, for `ov9d plan`: the frames it renders, and (single-object jobs)
// each object's views [begin, end) in it, or (multi-object jobs) its scenes [begin, end).
struct UnitPart {
    UnitSpec unit;
    long long frames = 0;
    struct Item {
        std::string name;  // an object, or "" for a range of scenes
        int begin = 0, end = 0;
    };
    std::vector<Item> items;
};

// The job's partition into `units` units (reads the object set's manifest, no mesh).
std::vector<UnitPart> plan_single_units(const SingleDatasetJob& job, int units);

// Renders the job. Progress goes to stderr. Throws ov9d::Error on bad input (a broken object
// only when strict), a refused output folder, or a failed write (then only whole files exist
// and no frame is marked done that is not).
SingleDatasetReport render_single_dataset(const SingleDatasetJob& job);

}  // namespace ov9d
