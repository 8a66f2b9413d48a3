// What a shard's gt9d.json says of each object, gathered once per dataset: BOP's
// models_info.json (extent, symmetries), objects.json (category) and OO3D-9D's
// class_list.json (the class id is the category's index in it).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ov9d/core/object_info.h"

namespace ov9d {

struct ShardObject {
    ObjectInfo info;    // from models_info.json; category from objects.json ("" if unknown)
    int class_id = -1;  // index of the category in class_list.json; -1 when not listed
};

struct DatasetObjects {
    std::map<int, ShardObject> by_id;  // obj_id →
    std::vector<std::string> class_list;
    // The object of an instance; throws ov9d::Error naming models_info.json when it has none.
    const ShardObject& at(int obj_id) const;
    std::string models_info_path;
};

// Reads <root>/models/models_info.json (required) and objects.json and class_list.json (each
// when present; without class_list.json the classes are the categories sorted by name). Throws
// ov9d::Error naming the file that is missing or malformed.
DatasetObjects read_dataset_objects(const std::string& root);
// The same over the work units of one job: their objects' union (an object in several units
// has the same record in each), class_list.json from the first.
DatasetObjects read_dataset_objects(const std::vector<std::string>& roots);

}  // namespace ov9d
