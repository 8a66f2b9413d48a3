// Symmetry annotations on disk: annotations/<object name>.json, one file per object, holding
// BOP's symmetries in the model frame (mm, origin at the bbox centre):
//   {"name": "can_001",
//    "symmetries_continuous": [{"axis": [0, 0, 1], "offset": [0, 0, 0]}],
//    "symmetries_discrete": [[1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]],
//    "note": "why, in words"}
// annotations/schema.json is the JSON Schema of the same.
#pragma once

#include <optional>
#include <string>

#include "ov9d/core/object_info.h"

namespace ov9d {

struct SymmetryAnnotation {
    std::string name;
    std::vector<RigidTransform> symmetries_discrete;
    std::vector<ContinuousSymmetry> symmetries_continuous;
    std::string note;
};

// Parses one annotation file; throws ov9d::Error naming the file on broken JSON, unknown keys,
// a name other than the file's stem, a non-rotation or a zero axis.
SymmetryAnnotation read_symmetry_annotation(const std::string& path);

// `<folder>/<name>.json` if it exists (nullopt otherwise; an empty folder means no annotations).
std::optional<SymmetryAnnotation> find_symmetry_annotation(const std::string& folder,
                                                           const std::string& name);

// Copies the annotation's symmetries into `info`, replacing any it had.
void apply_symmetry_annotation(const SymmetryAnnotation& annotation, ObjectInfo* info);

}  // namespace ov9d
