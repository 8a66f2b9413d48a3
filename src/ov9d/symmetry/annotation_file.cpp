#include "ov9d/symmetry/annotation_file.h"

#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/json_fields.h"

namespace ov9d {

SymmetryAnnotation read_symmetry_annotation(const std::string& path) {
    const Json json = read_json(path);
    if (!json.is_object())
        throw Error(path, "is " + describe_json_type(json) + ", expected an annotation object");
    for (const auto& item : json.items())
        if (item.key() != "name" && item.key() != "symmetries_discrete" &&
            item.key() != "symmetries_continuous" && item.key() != "note")
            throw Error(path, "unknown key '" + item.key() +
                                  "' (keys: name, symmetries_discrete, symmetries_continuous, "
                                  "note; see annotations/schema.json)");
    SymmetryAnnotation a;
    const std::string stem = std::filesystem::path(path).stem().string();
    if (json.contains("name")) {
        if (!json["name"].is_string()) throw Error(path, "name is not a string");
        a.name = json["name"].get<std::string>();
        if (a.name != stem)
            throw Error(path,
                        "names object '" + a.name + "' but the file is named for '" + stem + "'");
    } else {
        a.name = stem;
    }
    if (json.contains("note")) {
        if (!json["note"].is_string()) throw Error(path, "note is not a string");
        a.note = json["note"].get<std::string>();
    }
    // The schema is stricter than models_info.json: no extra keys in an axis entry, and no
    // identity among the discrete symmetries (it would make an asymmetric object DS).
    if (json.contains("symmetries_continuous") && json["symmetries_continuous"].is_array()) {
        const Json& list = json["symmetries_continuous"];
        for (size_t i = 0; i < list.size(); ++i)
            if (list[i].is_object())
                for (const auto& item : list[i].items())
                    if (item.key() != "axis" && item.key() != "offset")
                        throw Error(path, "symmetries_continuous[" + std::to_string(i) +
                                              "]: unknown key '" + item.key() +
                                              "' (keys: axis, offset)");
    }
    ObjectInfo info;
    symmetries_from_json(json, path, "", &info);
    for (size_t i = 0; i < info.symmetries_discrete.size(); ++i) {
        const RigidTransform& T = info.symmetries_discrete[i];
        if ((T.R - Mat3::Identity()).norm() < 1e-6 && T.t.norm() < 1e-6)
            throw Error(path, "symmetries_discrete[" + std::to_string(i) +
                                  "] is the identity; list only the other symmetries");
    }
    for (ContinuousSymmetry& s : info.symmetries_continuous) s.axis.normalize();
    a.symmetries_discrete = std::move(info.symmetries_discrete);
    a.symmetries_continuous = std::move(info.symmetries_continuous);
    return a;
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

}  // namespace ov9d
