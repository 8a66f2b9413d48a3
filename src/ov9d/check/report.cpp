// Presenting a CheckReport: one line per finding, a summary line, JSON for tools.
#include <tuple>

#include "ov9d/check/dataset_check.h"

namespace ov9d {

const char* severity_name(Severity s) {
    switch (s) {
        case Severity::Info:
            return "info";
        case Severity::Warning:
            return "warning";
        case Severity::Error:
            return "error";
    }
    return "error";
}

bool finding_less(const Finding& a, const Finding& b) {
    return std::tie(a.scene, a.im_id, a.gt_index, a.check, a.file, a.message) <
           std::tie(b.scene, b.im_id, b.gt_index, b.check, b.file, b.message);
}

std::string format_finding(const Finding& f) {
    std::string line = std::string(severity_name(f.severity)) + ": " + f.file + ": ";
    if (f.im_id >= 0) line += "im " + std::to_string(f.im_id) + " ";
    if (f.gt_index >= 0) line += "gt " + std::to_string(f.gt_index) + " ";
    if (f.im_id >= 0 || f.gt_index >= 0) line.back() = ':', line += ' ';
    return line + f.message;
}

std::vector<const Finding*> limit_findings(const CheckReport& report, int max_per_check,
                                           OmittedFindings* omitted) {
    std::vector<const Finding*> kept;
    OmittedFindings shown;
    for (const Finding& f : report.findings) {
        const std::pair<Severity, std::string> key(f.severity, f.check);
        if (max_per_check > 0 && shown[key] >= max_per_check) {
            if (omitted) ++(*omitted)[key];
            continue;
        }
        ++shown[key];
        kept.push_back(&f);
    }
    return kept;
}

namespace {

std::string counted(long long n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

std::string summary_line(const CheckReport& r) {
    return "checked " + counted(r.scenes, "scene", "scenes") + ", " +
           counted(r.images, "image", "images") + ", " +
           counted(r.instances, "instance", "instances") + ", " +
           counted(r.models, "model", "models") + ", " +
           counted(r.nocs_pixels, "NOCS pixel", "NOCS pixels") + ": " +
           counted(r.errors, "error", "errors") + ", " + counted(r.warnings, "warning", "warnings");
}

Json to_json(const CheckReport& r, int max_per_check) {
    OmittedFindings omitted;
    Json findings = Json::array();
    for (const Finding* f : limit_findings(r, max_per_check, &omitted))
        findings.push_back({{"severity", severity_name(f->severity)},
                            {"check", f->check},
                            {"file", f->file},
                            {"scene", f->scene},
                            {"im_id", f->im_id >= 0 ? Json(f->im_id) : Json()},
                            {"gt_index", f->gt_index >= 0 ? Json(f->gt_index) : Json()},
                            {"message", f->message}});
    Json omitted_json = Json::array();
    for (const auto& [key, n] : omitted)
        omitted_json.push_back(
            {{"severity", severity_name(key.first)}, {"check", key.second}, {"count", n}});
    return {{"dataset", r.root},
            {"ok", r.ok()},
            {"scenes", r.scenes},
            {"images", r.images},
            {"instances", r.instances},
            {"models", r.models},
            {"nocs_pixels", r.nocs_pixels},
            {"errors", r.errors},
            {"warnings", r.warnings},
            {"infos", r.infos},
            {"findings", findings},
            {"omitted", omitted_json}};
}

}  // namespace ov9d
