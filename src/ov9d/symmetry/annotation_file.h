// Symmetry annotations on disk: annotations/<object name>.json, one file per object, holding
// BOP's symmetries in the model frame (mm, origin at the bbox centre) and their review state:
//   {"name": "can_001",
//    "symmetries_continuous": [{"axis": [0, 0, 1], "offset": [0, 0, 0]}],
//    "symmetries_discrete": [[1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]],
//    "class": "continuous", "approximate": false,
//    "status": "accepted", "status_by": "ana", "status_at": "2026-12-17T02:00:00Z",
//    "revision": 3, "proposal": {…what `ov9d annotate propose` found, with its scores…},
//    "note": "why, in words"}
// Every key but `name` is optional: a hand-written file with symmetries alone is `accepted`.
// annotations/schema.json is the JSON Schema of the same.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ov9d/core/object_info.h"
#include "ov9d/io/bop_json.h"

namespace ov9d {

// proposed: the machine's, unreviewed; accepted / rejected: a person's verdict on it; edited: a
// person changed the symmetries. Only `proposed` files are ever overwritten by a new proposal.
enum class AnnotationStatus { Proposed, Accepted, Rejected, Edited };
const char* annotation_status_name(AnnotationStatus status);
// Throws ov9d::Error (naming `source`) on anything but the four names.
AnnotationStatus parse_annotation_status(const std::string& name, const std::string& source);

// One axis the proposer found, with its scores (symmetry/symmetry_score.h).
struct ProposedAxis {
    Vec3 axis = Vec3::UnitZ();      // unit, model frame
    Vec3 offset_mm = Vec3::Zero();  // a point of the axis: the surface's centroid
    int order = 0;                  // n-fold; 0: continuous
    double shape_score = 0, far_score = 0, color_score = 0;
    bool approximate = false;
    bool texture_breaks = false;
};

// What the proposer found and how sure it was, kept beside the symmetries a person reviews.
struct ProposalRecord {
    std::vector<ProposedAxis> axes;
    bool texture_breaks = false;
    double nearest_rejected_shape = 1;  // the best score of a rotation not kept
    double shape_floor = 0;
    std::string by;  // "ov9d 0.1.0 annotate propose"
};

struct SymmetryAnnotation {
    std::string name;
    std::vector<RigidTransform> symmetries_discrete;
    std::vector<ContinuousSymmetry> symmetries_continuous;
    std::string note;
    bool approximate = false;  // the symmetries hold only loosely (an apple's axis)
    AnnotationStatus status = AnnotationStatus::Accepted;
    std::string status_by, status_at;  // who set the status, and when (ISO 8601, UTC)
    int revision = 0;                  // +1 on every save: a stale save is refused
    std::optional<ProposalRecord> proposal;

    SymmetryClass symmetry_class() const;
};

// Parses one annotation file; throws ov9d::Error naming the file on broken JSON, unknown keys,
// a name other than the file's stem, a non-rotation, a zero axis, an unknown status or a
// `class` that contradicts the symmetries.
SymmetryAnnotation read_symmetry_annotation(const std::string& path);

// The same from a parsed document (a request body); `source` names it in errors and
// `expected_name` (if not empty) is the name it must carry.
SymmetryAnnotation symmetry_annotation_from_json(const Json& json, const std::string& source,
                                                 const std::string& expected_name);
Json to_json(const SymmetryAnnotation& annotation);

// Writes the file atomically (a reader sees the old file or the new one, never half of one).
void write_symmetry_annotation(const std::string& path, const SymmetryAnnotation& annotation);

// `<folder>/<name>.json` if it exists (nullopt otherwise; an empty folder means no annotations).
std::optional<SymmetryAnnotation> find_symmetry_annotation(const std::string& folder,
                                                           const std::string& name);

// Copies the annotation's symmetries into `info`, replacing any it had.
void apply_symmetry_annotation(const SymmetryAnnotation& annotation, ObjectInfo* info);

// What datasets and exports use of an annotation: a person's verdict. Accepted and edited files
// (and hand-written ones without a status) give their symmetries and return true; a rejected
// or a still-proposed file gives none, returns false and says why in `*unused` ("rejected",
// "a proposal nobody has reviewed"), for the caller's warning.
bool apply_reviewed_symmetries(const SymmetryAnnotation& annotation, ObjectInfo* info,
                               std::string* unused);

// `<folder>/<name>.json`'s reviewed symmetries into `info` (none when the file is absent); warns
// naming the file when it holds a rejected or unreviewed proposal. Throws as
// read_symmetry_annotation does.
void apply_reviewed_annotation_file(const std::string& folder, const std::string& name,
                                    ObjectInfo* info);

}  // namespace ov9d
