#include "ov9d/symmetry/annotation_file.h"

#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

SymmetryAnnotation read_symmetry_annotation(const std::string& path) {
    const Json json = read_json(path);
    JsonReader reader(json, path, UnknownKeys::Error, "", "see annotations/schema.json");
    if (!json.is_object())
        throw Error(path, "is " + describe_json_type(json) + ", expected an annotation object");
    SymmetryAnnotation a;
    const std::string stem = std::filesystem::path(path).stem().string();
    a.name = reader.string("name", stem);
    if (a.name != stem)
        throw Error(path, "names object '" + a.name + "' but the file is named for '" + stem + "'");
    a.note = reader.string("note", "");
    ObjectInfo info;
    read_symmetries(reader, &info);
    reader.finish();
    // The schema is stricter than models_info.json: no identity among the discrete symmetries
    // (it would make an asymmetric object DS).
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
