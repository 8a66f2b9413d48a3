// Omni6DPose's symmetry labels (its toolkit cutoop's SymLabel), which also label OmniObject3D
// meshes: `any` (every rotation) and, per model axis x / y / z, none | any (continuous) | half
// (180°) | quarter (90°). They name symmetries about the model axes only; ov9d's annotations
// name any axis, so a conversion says what it could not keep.
#pragma once

#include <string>
#include <vector>

#include "ov9d/core/object_info.h"
#include "ov9d/io/bop_json.h"

namespace ov9d {

enum class AxisSymmetry { None, Any, Half, Quarter };

struct CutoopSymLabel {
    bool any = false;
    AxisSymmetry x = AxisSymmetry::None, y = AxisSymmetry::None, z = AxisSymmetry::None;

    AxisSymmetry about(int axis) const { return axis == 0 ? x : axis == 1 ? y : z; }
    AxisSymmetry& about(int axis) { return axis == 0 ? x : axis == 1 ? y : z; }
    // cutoop's name for it: "any", "cube", "box", "z-cylinder", "y-flip", "none", …
    std::string name() const;
};

const char* axis_symmetry_name(AxisSymmetry s);  // "none", "any", "half", "quarter"

// {"any": false, "x": "none", "y": "any", "z": "none"}, strictly: unknown keys and values throw
// ov9d::Error naming `source` and `context`.
CutoopSymLabel cutoop_label_from_json(const Json& json, const std::string& source,
                                      const std::string& context);
Json to_json(const CutoopSymLabel& label);

// The largest label whose rotations are all symmetries of `info` (continuous axes within 1° of
// a model axis, turns matched within 3°, through the origin within 1% of the diameter). What the
// label cannot say (an axis off the model axes, a 3-fold axis, an offset axis) is described in
// `*lost`, "" if nothing.
CutoopSymLabel cutoop_label_of(const ObjectInfo& info, std::string* lost);

// The label's symmetries in BOP's form, about the model origin, as cutoop's rots_of_sym
// enumerates them (a cylinder's flip is about y, or about x for a y-cylinder).
void bop_symmetries_of(const CutoopSymLabel& label, std::vector<RigidTransform>* discrete,
                       std::vector<ContinuousSymmetry>* continuous);

}  // namespace ov9d
