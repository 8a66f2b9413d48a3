// A person's verdict on an annotation, as the review page sends it: accept, reject, or edit
// (axes, orders, continuous or discrete, approximate). Pure: the server reads the file, applies
// the review, and writes the result; the checks that keep two reviewers from overwriting each
// other (the revision) and that keep a body from carrying anything but a review live here too.
//
// Body: {"action": "accept" | "reject" | "edit", "by": "ana", "note": "…",
//        "edit": {"axes": [{"axis": [0, 0, 1], "order": 0, "flip": true}, …],
//                 "approximate": false}}
// order 0 is continuous; `flip` adds a 180° turn across a continuous axis (a can's).
#pragma once

#include <string>

#include "ov9d/io/bop_json.h"
#include "ov9d/symmetry/annotation_file.h"

namespace ov9d {

struct ReviewAxis {
    Vec3 axis = Vec3::UnitZ();
    int order = 0;  // 0: continuous; 2…12: n-fold
    bool flip = false;
};

// BOP's lists for axes through `offset_mm`: one continuous axis (with a flip across it if asked,
// or if a 2-fold axis perpendicular to it is given), every rotation for two or more continuous
// axes, else the group the n-fold axes generate. Throws ov9d::Error (naming `source`) on a zero
// axis, an order outside 2…12, an n-fold axis beside a continuous one that is not such a flip,
// or axes that do not close into a finite group.
void symmetries_from_axes(const std::vector<ReviewAxis>& axes, const Vec3& offset_mm,
                          const std::string& source, std::vector<RigidTransform>* discrete,
                          std::vector<ContinuousSymmetry>* continuous);

// The axes an edit form starts from: the annotation's current symmetries as symmetries_from_axes
// takes them (a continuous axis with its flip, or each discrete axis with its highest order).
std::vector<ReviewAxis> review_axes_of(const SymmetryAnnotation& a);

// The annotation after the review in `body` (parsed JSON) by `body.by` at `at`: status,
// symmetries (edit), revision + 1. Throws ov9d::Error (naming `source`, e.g. the request) on a
// body that is not exactly a review: unknown keys, an unknown action, an edit without axes.
SymmetryAnnotation apply_review(const SymmetryAnnotation& current, const Json& body,
                                const std::string& source, const std::string& at);

}  // namespace ov9d
