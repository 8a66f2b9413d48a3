#include "ov9d/eval/evaluate.h"

#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/core/stopwatch.h"
#include "ov9d/eval/curve_plot.h"
#include "ov9d/eval/nocs_compat.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/image_file.h"

namespace fs = std::filesystem;

namespace ov9d {

std::vector<CurvePanel> report_curve_panels(const EvalReport& report) {
    std::vector<CurvePanel> panels = {
        {"Precision vs 3D IoU", "IoU threshold", 1.0, {}},
        {"Precision vs rotation error", "rotation threshold (degrees)", 60.0, {}},
        {"Precision vs translation error", "translation threshold (cm)", 10.0, {}}};
    CurveSeries mean[3];
    for (const auto& [category, c] : report.curves) {
        const std::vector<double>* xs[3] = {&c.iou, &c.rotation_deg, &c.translation_cm};
        const std::vector<double>* ys[3] = {&c.iou_precision, &c.rotation_precision,
                                            &c.translation_precision};
        for (int p = 0; p < 3; ++p) {
            panels[p].series.push_back({category, *xs[p], *ys[p], false});
            if (mean[p].y.empty())
                mean[p] = {"mean", *xs[p], std::vector<double>(xs[p]->size(), 0), true};
            for (std::size_t i = 0; i < ys[p]->size(); ++i)
                mean[p].y[i] += (*ys[p])[i] / double(report.curves.size());
        }
    }
    for (int p = 0; p < 3; ++p)
        if (!mean[p].y.empty()) panels[p].series.push_back(mean[p]);
    return panels;
}

EvalOutcome evaluate(const EvalJob& job) {
    const auto start = SteadyClock::now();
    const PredictionsFile predictions = read_predictions_json(job.predictions);
    EvalOutcome o;
    o.input = match_predictions(job.dataset, predictions, job.iou_kind, job.threads);
    o.report = build_report(o.input, job.iou_kind, job.threads);
    Json json = report_json(o.report);
    json["dataset"] = job.dataset;
    json["predictions"] = job.predictions;
    json["method"] = predictions.method;
    const std::string title =
        "ov9d eval: " +
        (predictions.method.empty() ? std::string("predictions") : predictions.method) + " on " +
        fs::path(job.dataset).filename().string();
    o.markdown = report_markdown(o.report, title);
    if (job.compat_nocs) {
        const NocsCompatReport compat = nocs_compat_report(o.input);
        json["compat_nocs"] = nocs_compat_json(compat);
        o.markdown += "\n" + nocs_compat_markdown(compat);
    }

    make_folders(job.out);
    const fs::path out(job.out);
    write_file_atomic((out / "report.md").string(), o.markdown);
    write_file_atomic((out / "instances.csv").string(), instances_csv(o.input));
    const std::vector<CurvePanel> panels = report_curve_panels(o.report);
    write_file_atomic((out / "curves.svg").string(), curves_svg(panels));
    write_image_file((out / "curves.png").string(), curves_png(panels), "png", "", "curves PNG");
    write_file_atomic((out / "report.json").string(), json.dump(2) + "\n");
    o.seconds = seconds_since(start);
    return o;
}

}  // namespace ov9d
