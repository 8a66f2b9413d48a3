#include "ov9d/eval/eval_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ov9d/io/bop_json.h"

namespace ov9d {

EvalReport build_report(const EvalInput& input, IouKind iou_kind, int threads) {
    EvalReport r;
    r.iou_kind = iou_kind;
    r.unmatched_predictions = input.unmatched_predictions;
    r.obj_id_mismatches = input.obj_id_mismatches;
    std::map<std::string, std::vector<const EvalInstance*>> by_category;
    std::map<SymmetryClass, std::map<std::string, std::vector<const EvalInstance*>>> by_class;
    for (const EvalInstance& e : input.instances) {
        ++r.instances;
        if (e.posed)
            ++r.posed;
        else
            ++r.failures[e.status];
        by_category[e.category].push_back(&e);
        by_class[e.symmetry_class][e.category].push_back(&e);
    }
    std::vector<const GroupMetrics*> all;
    for (const auto& [category, group] : by_category) {
        r.categories[category] = group_metrics(group, input.symmetries, threads);
        r.curves[category] = precision_curves(group);
    }
    for (const auto& [category, m] : r.categories) all.push_back(&m);
    r.overall = mean_values(all);
    for (const auto& [cls, cats] : by_class) {
        std::vector<const GroupMetrics*> groups;
        for (const auto& [category, group] : cats)
            // A category of one symmetry class is its own class group: no need to recount.
            r.classes[cls][category] = group.size() == by_category.at(category).size()
                                           ? r.categories.at(category)
                                           : group_metrics(group, input.symmetries, threads);
        for (const auto& [category, m] : r.classes[cls]) groups.push_back(&m);
        r.class_means[cls] = mean_values(groups);
    }
    return r;
}

namespace {

Json number_or_null(double v) {
    return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json values_json(const std::array<double, kMetricCount>& values) {
    Json j = Json::object();
    for (int i = 0; i < kMetricCount; ++i) j[kMetricNames[i]] = number_or_null(values[i]);
    return j;
}

Json group_json(const GroupMetrics& m) {
    Json j = values_json(m.values);
    j["instances"] = m.instances;
    j["posed"] = m.posed;
    j["mean_rotation_deg"] = number_or_null(m.mean_rotation_deg);
    j["median_rotation_deg"] = number_or_null(m.median_rotation_deg);
    j["mean_translation_cm"] = number_or_null(m.mean_translation_cm);
    j["median_translation_cm"] = number_or_null(m.median_translation_cm);
    j["mean_iou"] = number_or_null(m.mean_iou);
    return j;
}

std::string percent(double v) {
    if (!std::isfinite(v)) return "–";
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.1f", 100 * v);
    return buf;
}

void table_header(std::ostringstream& out, const char* first) {
    out << "| " << first << " | n |";
    for (const char* name : kMetricNames) out << ' ' << name << " |";
    out << "\n|---|---:|";
    for (int i = 0; i < kMetricCount; ++i) out << "---:|";
    out << '\n';
}

void table_row(std::ostringstream& out, const std::string& name, const std::string& n,
               const std::array<double, kMetricCount>& values) {
    out << "| " << name << " | " << n << " |";
    for (double v : values) out << ' ' << percent(v) << " |";
    out << '\n';
}

}  // namespace

Json report_json(const EvalReport& r) {
    Json j = Json::object();
    j["iou"] = r.iou_kind == IouKind::Oriented ? "oriented" : "aabb";
    j["instances"] = r.instances;
    j["posed"] = r.posed;
    j["failures"] = r.failures;
    j["unmatched_predictions"] = r.unmatched_predictions;
    j["obj_id_mismatches"] = r.obj_id_mismatches;
    j["overall"] = values_json(r.overall);
    j["categories"] = Json::object();
    for (const auto& [c, m] : r.categories) j["categories"][c] = group_json(m);
    j["symmetry_classes"] = Json::object();
    for (const auto& [cls, cats] : r.classes) {
        Json k = Json::object();
        k["mean"] = values_json(r.class_means.at(cls));
        k["categories"] = Json::object();
        for (const auto& [c, m] : cats) k["categories"][c] = group_json(m);
        j["symmetry_classes"][symmetry_class_short_name(cls)] = k;
    }
    j["curves"] = Json::object();
    for (const auto& [c, curve] : r.curves)
        j["curves"][c] = {{"iou", curve.iou},
                          {"iou_precision", curve.iou_precision},
                          {"rotation_deg", curve.rotation_deg},
                          {"rotation_precision", curve.rotation_precision},
                          {"translation_cm", curve.translation_cm},
                          {"translation_precision", curve.translation_precision}};
    return j;
}

std::string report_markdown(const EvalReport& r, const std::string& title) {
    std::ostringstream out;
    out << "# " << title << "\n\n";
    out << r.instances << " instances, " << r.posed << " with a pose; 3D IoU "
        << (r.iou_kind == IouKind::Oriented ? "of the oriented boxes (exact)"
                                            : "of the camera-frame axis-aligned boxes")
        << "; symmetry-aware errors. Precision in %.\n\n";
    table_header(out, "category");
    for (const auto& [c, m] : r.categories)
        table_row(out, c, std::to_string(m.instances), m.values);
    table_row(out, "**mean**", std::to_string(r.instances), r.overall);
    out << "\n## By symmetry class (mean over the categories' instances of each class)\n\n";
    table_header(out, "class");
    for (const auto& [cls, means] : r.class_means) {
        int n = 0;
        for (const auto& [c, m] : r.classes.at(cls)) n += m.instances;
        table_row(out, symmetry_class_short_name(cls), std::to_string(n), means);
    }
    out << "\n## Errors\n\n| category | posed | mean rotation (°) | median rotation (°) | "
           "mean translation (cm) | median translation (cm) | mean IoU |\n"
           "|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& [c, m] : r.categories) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "| %s | %d/%d | %.2f | %.2f | %.2f | %.2f | %.3f |\n",
                      c.c_str(), m.posed, m.instances, m.mean_rotation_deg, m.median_rotation_deg,
                      m.mean_translation_cm, m.median_translation_cm, m.mean_iou);
        out << buf;
    }
    if (!r.failures.empty()) {
        out << "\n## Instances without a pose\n\n";
        for (const auto& [status, n] : r.failures) out << "- " << n << " × " << status << '\n';
    }
    if (r.unmatched_predictions)
        out << "\n"
            << r.unmatched_predictions
            << " predictions name no annotated instance and were ignored.\n";
    return out.str();
}

std::string instances_csv(const EvalInput& input) {
    std::ostringstream out;
    out << "split,scene,im_id,gt_index,obj_id,category,symmetry,status,rotation_deg,"
           "translation_cm,iou\n";
    for (const EvalInstance& e : input.instances) {
        std::string status = e.status;
        for (char& ch : status)
            if (ch == ',' || ch == '\n') ch = ';';
        out << e.split << ',' << e.scene << ',' << e.im_id << ',' << e.gt_index << ',' << e.obj_id
            << ',' << e.category << ',' << symmetry_class_short_name(e.symmetry_class) << ','
            << status << ',';
        if (e.posed)
            out << python_float_repr(e.rotation_deg) << ','
                << python_float_repr(e.translation_mm / 10) << ',' << python_float_repr(e.iou);
        else
            out << ",,";
        out << '\n';
    }
    return out.str();
}

}  // namespace ov9d
