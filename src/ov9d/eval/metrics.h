// The paper's metrics over a group of instances (a category, or a category's instances of one
// symmetry class): Abs IoU@25/50/75, Abs n°m cm, and the relative precision Rel n°m cm, plus
// precision curves against each threshold.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ov9d/eval/eval_instances.h"

namespace ov9d {

// Column order of every table: 3 IoU, 4 Abs pose, 3 Rel pose thresholds.
constexpr int kMetricCount = 10;
extern const std::array<const char*, kMetricCount> kMetricNames;  // "IoU25", …, "Rel10°10cm"

struct GroupMetrics {
    int instances = 0;
    int posed = 0;
    // Fractions in [0, 1]; NaN where undefined (Rel with fewer than 2 instances).
    std::array<double, kMetricCount> values{};
    double mean_rotation_deg = 0, median_rotation_deg = 0;  // over posed instances
    double mean_translation_cm = 0, median_translation_cm = 0;
    double mean_iou = 0;  // over all instances, 0 for those without a pose
};

// Abs: an instance passes IoU@τ when its IoU ≥ τ, n°m cm when rotation ≤ n° and translation
// ≤ m cm; one without a pose fails all; the value is the fraction of the group's instances.
// Rel (OV9D's Eq.): with rel_k = gt_k⁻¹ ∘ pred_k, max over j of (1/(N−1)) · #{k ≠ j : rel_k
// within n° and m cm of rel_j}, the distance modulo the symmetries of k's object
// (symmetric_relative_distance).
GroupMetrics group_metrics(const std::vector<const EvalInstance*>& group,
                           const std::map<int, SymmetryModel>& symmetries, int threads = 0);

// Fraction of the group passing each threshold of 0:0.01:1 (IoU ≥), 0:0.5:60° and
// 0:0.1:10 cm (≤): the AP curves' precision.
struct PrecisionCurves {
    std::vector<double> iou, rotation_deg, translation_cm;  // thresholds
    std::vector<double> iou_precision, rotation_precision, translation_precision;
};
PrecisionCurves precision_curves(const std::vector<const EvalInstance*>& group);

// The mean of each value over groups, NaNs skipped (NaN when all are).
std::array<double, kMetricCount> mean_values(const std::vector<const GroupMetrics*>& groups);

}  // namespace ov9d
