#include "ov9d/symmetry/annotation_file.h"

#include <cctype>
#include <cmath>
#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {
namespace {

constexpr const char* kStatusNames[] = {"proposed", "accepted", "rejected", "edited"};

// An axis as the file has it when it is unit length to print precision, so that saving a file
// again does not rewrite its axes; normalised when it is not ([0, 0, 2]).
Vec3 unit_as_written(const Vec3& axis) {
    return std::abs(axis.norm() - 1) < 1e-6 ? axis : Vec3(axis.normalized());
}

// ISO 8601 UTC as the writers stamp it: 2026-12-17T02:00:00Z.
bool is_utc_timestamp(const std::string& s) {
    static const char* pattern = "dddd-dd-ddTdd:dd:ddZ";
    if (s.size() != 20) return false;
    for (size_t i = 0; i < s.size(); ++i)
        if (pattern[i] == 'd' ? !std::isdigit(static_cast<unsigned char>(s[i]))
                              : s[i] != pattern[i])
            return false;
    return true;
}

Json vec3_json(const Vec3& v) {
    return Json::array({v.x(), v.y(), v.z()});
}

ProposalRecord read_proposal(JsonReader reader) {
    ProposalRecord p;
    for (JsonReader& axis : reader.elements("axes")) {
        ProposedAxis a;
        a.axis = axis.vec3("axis");
        if (!(a.axis.norm() > 0)) axis.fail("axis", "is zero");
        a.axis = unit_as_written(a.axis);
        a.offset_mm = axis.vec3("offset");
        a.order = axis.integer("order");
        if (a.order != 0 && (a.order < 2 || a.order > 1000))
            axis.fail("order",
                      "is " + std::to_string(a.order) + ", expected 0 (continuous) or 2 or more");
        a.shape_score = axis.number("shape_score", 0);
        a.far_score = axis.number("far_score", 0);
        a.color_score = axis.number("color_score", 0);
        a.approximate = axis.boolean("approximate", false);
        a.texture_breaks = axis.boolean("texture_breaks", false);
        p.axes.push_back(a);
    }
    p.texture_breaks = reader.boolean("texture_breaks", false);
    p.nearest_rejected_shape = reader.number("nearest_rejected_shape", 1);
    p.shape_floor = reader.number("shape_floor", 0);
    p.by = reader.string("by", "");
    return p;
}

Json proposal_json(const ProposalRecord& p) {
    Json axes = Json::array();
    for (const ProposedAxis& a : p.axes)
        axes.push_back({{"axis", vec3_json(a.axis)},
                        {"offset", vec3_json(a.offset_mm)},
                        {"order", a.order},
                        {"shape_score", a.shape_score},
                        {"far_score", a.far_score},
                        {"color_score", a.color_score},
                        {"approximate", a.approximate},
                        {"texture_breaks", a.texture_breaks}});
    return {{"axes", axes},
            {"texture_breaks", p.texture_breaks},
            {"nearest_rejected_shape", p.nearest_rejected_shape},
            {"shape_floor", p.shape_floor},
            {"by", p.by}};
}

}  // namespace

const char* annotation_status_name(AnnotationStatus status) {
    return kStatusNames[static_cast<int>(status)];
}

AnnotationStatus parse_annotation_status(const std::string& name, const std::string& source) {
    for (int i = 0; i < 4; ++i)
        if (name == kStatusNames[i]) return static_cast<AnnotationStatus>(i);
    throw Error(source, "status '" + name + "' is none of proposed, accepted, rejected, edited");
}

SymmetryClass SymmetryAnnotation::symmetry_class() const {
    ObjectInfo info;
    apply_symmetry_annotation(*this, &info);
    return info.symmetry_class();
}

SymmetryAnnotation symmetry_annotation_from_json(const Json& json, const std::string& source,
                                                 const std::string& expected_name) {
    JsonReader reader(json, source, UnknownKeys::Error, "", "see annotations/schema.json");
    if (!json.is_object())
        throw Error(source, "is " + describe_json_type(json) + ", expected an annotation object");
    SymmetryAnnotation a;
    a.name = expected_name.empty() ? reader.string("name") : reader.string("name", expected_name);
    if (!expected_name.empty() && a.name != expected_name)
        throw Error(source, "names object '" + a.name + "' but the file is named for '" +
                                expected_name + "'");
    a.note = reader.string("note", "");
    ObjectInfo info;
    read_symmetries(reader, &info);
    // The schema is stricter than models_info.json: no identity among the discrete symmetries
    // (it would make an asymmetric object DS).
    for (size_t i = 0; i < info.symmetries_discrete.size(); ++i) {
        const RigidTransform& T = info.symmetries_discrete[i];
        if ((T.R - Mat3::Identity()).norm() < 1e-6 && T.t.norm() < 1e-6)
            throw Error(source, "symmetries_discrete[" + std::to_string(i) +
                                    "] is the identity; list only the other symmetries");
    }
    for (ContinuousSymmetry& s : info.symmetries_continuous) s.axis = unit_as_written(s.axis);
    a.symmetries_discrete = std::move(info.symmetries_discrete);
    a.symmetries_continuous = std::move(info.symmetries_continuous);
    a.approximate = reader.boolean("approximate", false);
    if (reader.has("status")) a.status = parse_annotation_status(reader.string("status"), source);
    a.status_by = reader.string("status_by", "");
    a.status_at = reader.string("status_at", "");
    if (!a.status_at.empty() && !is_utc_timestamp(a.status_at))
        reader.fail("status_at",
                    "is '" + a.status_at + "', expected ISO 8601 UTC like 2026-12-17T02:00:00Z");
    a.revision = reader.integer("revision", 0);
    if (a.revision < 0) reader.fail("revision", "is negative");
    if (reader.has("proposal")) a.proposal = read_proposal(reader.child("proposal"));
    if (reader.has("class")) {
        const std::string stated = reader.string("class");
        // The schema's names only (parse_symmetry_class also reads the paper's NS / DS / CS).
        if (stated != "none" && stated != "discrete" && stated != "continuous")
            reader.fail("class", "is '" + stated + "', expected none, discrete or continuous");
        const SymmetryClass c = parse_symmetry_class(stated);
        if (c != a.symmetry_class())
            reader.fail("class", "says '" + stated + "' but the symmetries listed make it '" +
                                     symmetry_class_name(a.symmetry_class()) + "'");
    }
    reader.finish();
    return a;
}

SymmetryAnnotation read_symmetry_annotation(const std::string& path) {
    return symmetry_annotation_from_json(read_json(path), path,
                                         std::filesystem::path(path).stem().string());
}

Json to_json(const SymmetryAnnotation& a) {
    ObjectInfo info;
    apply_symmetry_annotation(a, &info);
    Json json = {{"name", a.name},
                 {"class", symmetry_class_name(a.symmetry_class())},
                 {"approximate", a.approximate},
                 {"status", annotation_status_name(a.status)},
                 {"revision", a.revision},
                 {"symmetries_discrete", Json::array()},
                 {"symmetries_continuous", Json::array()}};
    symmetries_to_json(info, &json);
    if (!a.note.empty()) json["note"] = a.note;
    if (!a.status_by.empty()) json["status_by"] = a.status_by;
    if (!a.status_at.empty()) json["status_at"] = a.status_at;
    if (a.proposal) json["proposal"] = proposal_json(*a.proposal);
    return json;
}

void write_symmetry_annotation(const std::string& path, const SymmetryAnnotation& annotation) {
    // One key per line, each value on its line: matrices stay readable rows, and a diff of two
    // reviews shows which key changed.
    const Json json = to_json(annotation);
    std::string text = "{\n";
    size_t i = 0;
    for (const auto& [key, value] : json.items())
        text += "  " + Json(key).dump() + ": " + value.dump() + (++i < json.size() ? ",\n" : "\n");
    write_file_atomic(path, text + "}\n");
}

std::optional<SymmetryAnnotation> find_symmetry_annotation(const std::string& folder,
                                                           const std::string& name) {
    if (folder.empty()) return std::nullopt;
    const std::filesystem::path path = std::filesystem::path(folder) / (name + ".json");
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return std::nullopt;
    return read_symmetry_annotation(path.string());
}

void apply_symmetry_annotation(const SymmetryAnnotation& annotation, ObjectInfo* info) {
    info->symmetries_discrete = annotation.symmetries_discrete;
    info->symmetries_continuous = annotation.symmetries_continuous;
}

bool apply_reviewed_symmetries(const SymmetryAnnotation& annotation, ObjectInfo* info,
                               std::string* unused) {
    info->symmetries_discrete.clear();
    info->symmetries_continuous.clear();
    switch (annotation.status) {
        case AnnotationStatus::Accepted:
        case AnnotationStatus::Edited:
            apply_symmetry_annotation(annotation, info);
            if (unused) unused->clear();
            return true;
        case AnnotationStatus::Rejected:
            if (unused) *unused = "rejected";
            return false;
        case AnnotationStatus::Proposed:
            if (unused) *unused = "a proposal nobody has reviewed";
            return false;
    }
    return false;
}

void apply_reviewed_annotation_file(const std::string& folder, const std::string& name,
                                    ObjectInfo* info) {
    const std::optional<SymmetryAnnotation> a = find_symmetry_annotation(folder, name);
    if (!a) return;
    std::string unused;
    if (!apply_reviewed_symmetries(*a, info, &unused))
        warn((std::filesystem::path(folder) / (name + ".json")).string(),
             "symmetries not used: " + unused +
                 " (review it with `ov9d annotate serve`); the object counts as asymmetric");
}

}  // namespace ov9d
