#include "ov9d/shard/dataset_objects.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/objects_json.h"

namespace ov9d {
namespace {

std::vector<std::string> read_class_list(const std::string& path) {
    const Json json = read_json(path);
    if (!json.is_array()) throw Error(path, "class_list.json must be a list of category names");
    std::vector<std::string> classes;
    for (const Json& name : json) {
        if (!name.is_string()) throw Error(path, "class_list.json must hold only strings");
        classes.push_back(name.get<std::string>());
    }
    return classes;
}

// obj_id → name from objects.json, when it has names (read_object_categories checks the rest).
std::map<int, std::string> read_object_names(const DatasetLayout& layout) {
    std::map<int, std::string> names;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(layout.objects_json(), ec)) return names;
    const Json objects = read_json(layout.objects_json());
    for (const auto& [id, entry] : id_keyed_entries(objects, layout.objects_json(), "obj_id")) {
        const auto name = entry->find("name");
        if (name != entry->end() && name->is_string()) names[id] = name->get<std::string>();
    }
    return names;
}

}  // namespace

const ShardObject& DatasetObjects::at(int obj_id) const {
    const auto it = by_id.find(obj_id);
    if (it == by_id.end())
        throw Error(models_info_path, "no entry for obj_id " + std::to_string(obj_id) +
                                          ", which scene_gt.json names");
    return it->second;
}

DatasetObjects read_dataset_objects(const std::string& root) {
    return read_dataset_objects(std::vector<std::string>{root});
}

DatasetObjects read_dataset_objects(const std::vector<std::string>& roots) {
    if (roots.empty()) throw Error("", "no dataset folder given");
    DatasetObjects objects;
    std::error_code ec;
    for (const std::string& root : roots) {
        DatasetLayout layout;
        layout.root = root;
        const std::string models_info = layout.models_info_json();
        if (objects.models_info_path.empty()) objects.models_info_path = models_info;
        if (!std::filesystem::is_regular_file(models_info, ec))
            throw Error(models_info,
                        "missing: shards carry each instance's size and symmetries "
                        "from it");
        const std::map<int, std::string> categories = read_object_categories(root);
        const std::map<int, std::string> names = read_object_names(layout);
        for (const auto& [obj_id, info] : read_models_info(models_info)) {
            const auto [it, fresh] = objects.by_id.emplace(obj_id, ShardObject{});
            if (!fresh) continue;  // the first root's record
            ShardObject& o = it->second;
            o.info = info;
            o.info.obj_id = obj_id;
            const auto c = categories.find(obj_id);
            if (c != categories.end()) o.info.category = c->second;
            const auto n = names.find(obj_id);
            if (n != names.end()) o.info.name = n->second;
        }
    }
    DatasetLayout first;
    first.root = roots.front();
    if (std::filesystem::is_regular_file(first.class_list_json(), ec)) {
        objects.class_list = read_class_list(first.class_list_json());
    } else {
        std::set<std::string> names;
        for (const auto& [id, o] : objects.by_id)
            if (!o.info.category.empty()) names.insert(o.info.category);
        objects.class_list.assign(names.begin(), names.end());
    }
    for (auto& [id, o] : objects.by_id) {
        const auto it =
            std::find(objects.class_list.begin(), objects.class_list.end(), o.info.category);
        o.class_id = it == objects.class_list.end() ? -1 : int(it - objects.class_list.begin());
    }
    return objects;
}

}  // namespace ov9d
