// The numbers hughw19/NOCS_CVPR2019's utils.py computes, reproduced formula by formula, so
// results can be compared with papers that used it — quirks included:
// - compute_3d_iou_new takes np.amax/np.amin over axis 0 of the 3×8 corner array, i.e. per
//   corner over its x, y, z (8 values), not per axis over the corners; its "IoU" is the ratio of
//   products of those 8 differences. Continuous-symmetric objects: the best of 20 rotations of
//   the prediction about its y axis.
// - compute_RT_degree_cm_symmetry: for continuous-symmetric objects the angle between the y
//   axes (y, whatever the annotation says), for discrete ones the better of R and R·diag(−1, 1,
//   −1) (its phone/eggbox/glue rule), else arccos((tr R₁R₂ᵀ − 1)/2) unclipped — NaN when rounding
//   puts the argument past 1, and NaN passes no threshold; translation in cm.
// - Per image and category, predictions sorted by score and matched greedily: for 3D IoU the
//   ground truth of highest IoU above the threshold (strictly); for poses the ones matched at
//   IoU > 0.1, then by the smallest degree + cm sum within the thresholds.
// - VOC AP from the matches sorted by score (precision made monotone, summed over recall
//   steps), per category, averaged over categories.
// Symmetry classes come from models_info (NOCS keyed them on its category names).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "ov9d/core/pose9d.h"
#include "ov9d/eval/eval_instances.h"

namespace ov9d {

// utils.py's compute_3d_iou_new for RT = [R | t] (mm) and scales = sizes (mm); `symmetric`
// selects the 20 y rotations of the first box.
double nocs_compat_iou(const Pose9D& pred, const Pose9D& gt, bool symmetric);
// utils.py's compute_RT_degree_cm_symmetry: {degrees, cm}.
std::array<double, 2> nocs_compat_rt_error(const Pose9D& pred, const Pose9D& gt,
                                           SymmetryClass symmetry);
// utils.py's compute_ap_from_matches_scores: pred_matched[i] ↔ pred_scores[i]; n_gt ground
// truths.
double nocs_compat_voc_ap(const std::vector<bool>& pred_matched,
                          const std::vector<double>& pred_scores, int n_gt);

struct NocsCompatReport {
    std::vector<double> iou_thresholds;  // 0:0.01:1
    std::vector<double> degree_thresholds{5, 10, 15};
    std::vector<double> cm_thresholds{5, 10, 15};
    std::map<std::string, std::vector<double>> iou_ap;                // category → per threshold
    std::map<std::string, std::vector<std::vector<double>>> pose_ap;  // [degree][cm]
    std::vector<double> mean_iou_ap;
    std::vector<std::vector<double>> mean_pose_ap;
};

NocsCompatReport nocs_compat_report(const EvalInput& input);
Json nocs_compat_json(const NocsCompatReport& report);
std::string nocs_compat_markdown(const NocsCompatReport& report);

}  // namespace ov9d
