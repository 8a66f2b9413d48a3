// The instances to score: every annotated instance of a dataset (scene_gt.json, with its
// object's size and symmetries from models_info.json and category from objects.json), each
// with the prediction made for it (matched by split, scene, im_id and gt_index) and its
// symmetry-aware errors.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ov9d/eval/box_iou.h"
#include "ov9d/eval/symmetry_model.h"
#include "ov9d/io/predictions.h"

namespace ov9d {

struct EvalInstance {
    std::string split, scene;
    int im_id = 0, gt_index = 0, obj_id = 0;
    std::string category;
    SymmetryClass symmetry_class = SymmetryClass::None;
    Pose9D gt;           // the bbox centre's pose and the bbox extents
    bool posed = false;  // a prediction with a pose exists
    Pose9D pred;
    double score = 0;
    std::string status;  // the prediction's FitStatus name, or "no prediction"
    // Meaningful when posed: symmetry-aware errors (degrees, mm) and IoU.
    double rotation_deg = 0, translation_mm = 0, iou = 0;
    RigidTransform relative;  // gt⁻¹ ∘ pred, for the relative metrics
};

struct EvalInput {
    std::vector<EvalInstance> instances;      // (split, scene, im_id, gt_index) order
    std::map<int, SymmetryModel> symmetries;  // obj_id →
    int unmatched_predictions = 0;            // predictions naming no annotated instance
    int obj_id_mismatches = 0;  // predictions whose obj_id differs from the instance's
};

// Reads the dataset's ground truth and pairs it with `predictions`; computes every instance's
// errors (in parallel, `threads` 0 = all cores). Throws ov9d::Error naming the file on a
// dataset that cannot be read, an obj_id without a models_info.json entry, or two predictions
// for one instance.
EvalInput match_predictions(const std::string& dataset, const PredictionsFile& predictions,
                            IouKind iou_kind, int threads = 0);

// Fills the errors of instances already paired (for tests and benchmarks that build
// instances in memory).
void compute_errors(std::vector<EvalInstance>* instances,
                    const std::map<int, SymmetryModel>& symmetries, IouKind iou_kind,
                    int threads = 0);

}  // namespace ov9d
