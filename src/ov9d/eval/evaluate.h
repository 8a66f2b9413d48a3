// `ov9d eval` as a library call: a dataset's ground truth against a predictions.json, scored
// and written to a report folder.
#pragma once

#include <string>

#include "ov9d/eval/eval_report.h"

namespace ov9d {

struct EvalJob {
    std::string dataset;
    std::string predictions;  // predictions.json
    std::string out;          // report folder, created if missing
    IouKind iou_kind = IouKind::Oriented;
    bool compat_nocs = false;  // also NOCS_CVPR2019's utils.py numbers (nocs_compat.h)
    int threads = 0;
};

struct EvalOutcome {
    EvalInput input;
    EvalReport report;
    std::string markdown;  // report.md's text
    double seconds = 0;
};

// Writes OUT/report.json, report.md, instances.csv, curves.png and curves.svg (and with
// compat_nocs the NOCS numbers into both reports). Throws ov9d::Error on unreadable input or a
// failed write; files are written atomically, report.json last.
EvalOutcome evaluate(const EvalJob& job);

// The curves of every category and their mean, as three panels: IoU, rotation, translation.
std::vector<struct CurvePanel> report_curve_panels(const EvalReport& report);

}  // namespace ov9d
