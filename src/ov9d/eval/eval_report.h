// A whole evaluation: the metrics per category, per symmetry class (NS / DS / CS) and overall
// (the mean over categories), the precision curves per category, and how many instances had
// no pose and why; written as report.json, report.md (the paper's table, in %),
// instances.csv (every instance's errors) and the curves (curves.png, curves.svg).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ov9d/eval/metrics.h"

namespace ov9d {

struct EvalReport {
    IouKind iou_kind = IouKind::Oriented;
    std::map<std::string, GroupMetrics> categories;
    std::map<std::string, PrecisionCurves> curves;  // per category
    // Per symmetry class: each category's instances of that class, and their mean.
    std::map<SymmetryClass, std::map<std::string, GroupMetrics>> classes;
    std::map<SymmetryClass, std::array<double, kMetricCount>> class_means;
    std::array<double, kMetricCount> overall{};  // mean over categories
    int instances = 0, posed = 0;
    std::map<std::string, int> failures;  // status → instances
    int unmatched_predictions = 0, obj_id_mismatches = 0;
};

EvalReport build_report(const EvalInput& input, IouKind iou_kind, int threads = 0);

// Fractions in [0, 1], null where undefined.
Json report_json(const EvalReport& report);
// The paper's layout, in %: one row per category, then the mean; then per symmetry class.
std::string report_markdown(const EvalReport& report, const std::string& title);
// One line per instance: split, scene, im_id, gt_index, obj_id, category, symmetry class,
// status, rotation_deg, translation_cm, iou (empty when not posed).
std::string instances_csv(const EvalInput& input);

}  // namespace ov9d
