#include "ov9d/symmetry/annotation_export.h"

#include <filesystem>
#include <map>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/json_reader.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/symmetry/annotation_lock.h"
#include "ov9d/symmetry/cutoop_label.h"

namespace ov9d {
namespace {

std::string annotation_path(const std::string& dir, const std::string& name) {
    return (std::filesystem::path(dir) / (name + ".json")).string();
}

// The object's models_info entry with the reviewed symmetries, and how they were found.
ExportEntry exported_info(const std::string& annotations_dir, const ObjectEntry& object, int obj_id,
                          ObjectInfo* info) {
    const Model model = load_model(object.mesh_path, object.unit_request());
    *info = model.info;
    info->obj_id = obj_id;
    info->name = object.name;
    info->category = object.category;
    info->symmetries_discrete.clear();  // none unless a person's verdict gives some
    info->symmetries_continuous.clear();
    ExportEntry entry;
    entry.name = object.name;
    entry.obj_id = obj_id;
    if (const auto a = find_symmetry_annotation(annotations_dir, object.name)) {
        if (apply_reviewed_symmetries(*a, info, nullptr))
            entry.state = ExportState::Exported;
        else
            entry.state = a->status == AnnotationStatus::Rejected ? ExportState::Rejected
                                                                  : ExportState::Unreviewed;
    }
    entry.symmetry_class = info->symmetry_class();
    return entry;
}

// Each object of the set: its info as exported, and the report's entry.
ExportReport export_infos(const std::string& annotations_dir, const ObjectSet& set,
                          std::vector<ObjectInfo>* infos) {
    ExportReport report;
    for (size_t i = 0; i < set.objects.size(); ++i) {
        ObjectInfo info;
        report.objects.push_back(
            exported_info(annotations_dir, set.objects[i], static_cast<int>(i) + 1, &info));
        infos->push_back(std::move(info));
    }
    return report;
}

Json cutoop_instance(const ObjectEntry& object, const ObjectInfo& info, const Json& symmetry,
                     int class_label) {
    const Vec3 size_m = info.bbox_size_mm / 1000;
    return {{"object_id", object.name},
            {"source", "ov9d"},
            {"name", object.name},
            {"obj_path", object.mesh},
            {"tag",
             {{"datatype", "train"},
              {"sceneChanger", false},
              {"symmetry", symmetry},
              {"materialOptions", Json::array()},
              {"upAxis", Json::array({"y"})}}},
            {"class_label", class_label},
            {"class_name", object.category},
            {"dimensions", Json::array({size_m.x(), size_m.y(), size_m.z()})}};
}

}  // namespace

const char* export_state_name(ExportState s) {
    switch (s) {
        case ExportState::Exported:
            return "exported";
        case ExportState::Rejected:
            return "rejected";
        case ExportState::Unreviewed:
            return "unreviewed";
        case ExportState::Missing:
            return "missing";
    }
    return "";
}

int ExportReport::count(ExportState s) const {
    int n = 0;
    for (const ExportEntry& e : objects) n += e.state == s;
    return n;
}

ExportReport export_models_info(const std::string& annotations_dir, const ObjectSet& set,
                                const std::string& out_path) {
    std::vector<ObjectInfo> infos;
    ExportReport report = export_infos(annotations_dir, set, &infos);
    ModelsInfo models;
    for (ObjectInfo& info : infos) models.emplace(info.obj_id, std::move(info));
    write_models_info(out_path, models);
    return report;
}

ExportReport export_cutoop(const std::string& annotations_dir, const ObjectSet& set,
                           const std::string& out_path) {
    std::vector<ObjectInfo> infos;
    ExportReport report = export_infos(annotations_dir, set, &infos);
    std::map<std::string, int> class_labels;  // by first appearance in the set
    Json class_list = Json::array(), instances = Json::object();
    for (size_t i = 0; i < set.objects.size(); ++i) {
        const ObjectEntry& object = set.objects[i];
        auto [it, added] =
            class_labels.emplace(object.category, static_cast<int>(class_labels.size()));
        if (added)
            class_list.push_back({{"name", object.category},
                                  {"label", it->second},
                                  {"instance_ids", Json::array()},
                                  {"stat", Json::object()}});
        class_list[it->second]["instance_ids"].push_back(object.name);
        const CutoopSymLabel label = cutoop_label_of(infos[i], &report.objects[i].lost);
        instances[object.name] = cutoop_instance(object, infos[i], to_json(label), it->second);
    }
    const Json meta = {{"class_list", class_list}, {"instance_dict", instances}};
    write_file_atomic(out_path, meta.dump(2) + "\n");
    return report;
}

std::vector<ImportEntry> import_cutoop(const std::string& cutoop_path, const std::string& out_dir,
                                       const std::string& by, const std::string& at) {
    const Json json = read_json(cutoop_path);
    if (!json.is_object())
        throw Error(cutoop_path,
                    "is " + describe_json_type(json) +
                        ", expected cutoop's object metadata or a {name: SymLabel} map");
    // Either cutoop's ObjectMetaData or a plain map of labels.
    std::vector<std::pair<std::string, CutoopSymLabel>> labels;
    if (json.contains("instance_dict")) {
        for (const auto& [name, instance] : json.at("instance_dict").items()) {
            if (!instance.is_object() || !instance.contains("tag") ||
                !instance.at("tag").contains("symmetry"))
                throw Error(cutoop_path, "instance_dict." + name + " has no tag.symmetry");
            labels.emplace_back(name, cutoop_label_from_json(instance.at("tag").at("symmetry"),
                                                             cutoop_path, "instance_dict." + name));
        }
    } else {
        for (const auto& [name, label] : json.items())
            labels.emplace_back(name, cutoop_label_from_json(label, cutoop_path, name));
    }
    make_folders(out_dir);
    std::vector<ImportEntry> entries;
    for (const auto& [name, label] : labels) {
        ImportEntry e;
        e.name = name;
        if (!is_annotation_name(name))
            throw Error(cutoop_path, "'" + name +
                                         "' cannot name an annotation file (letters, digits, '_', "
                                         "'-', '.'; no path)");
        const std::string path = annotation_path(out_dir, name);
        const AnnotationFolderLock lock(out_dir);
        int revision = 0;
        std::error_code ec;
        if (std::filesystem::exists(path, ec)) {
            try {
                const SymmetryAnnotation existing = read_symmetry_annotation(path);
                revision = existing.revision + 1;
                if (existing.status != AnnotationStatus::Proposed)
                    e.detail =
                        std::string("kept: status ") + annotation_status_name(existing.status);
            } catch (const Error& err) {
                e.detail = std::string("kept: unreadable (") + err.what() + ")";
            }
        }
        if (!e.detail.empty()) {
            entries.push_back(e);
            continue;
        }
        SymmetryAnnotation a;
        a.name = name;
        bop_symmetries_of(label, &a.symmetries_discrete, &a.symmetries_continuous);
        a.status = AnnotationStatus::Proposed;
        a.status_by = by;
        a.status_at = at;
        a.revision = revision;
        a.note = "imported from cutoop's SymLabel '" + label.name() + "'";
        write_symmetry_annotation(path, a);
        e.written = true;
        e.detail = label.name();
        entries.push_back(e);
    }
    return entries;
}

}  // namespace ov9d
