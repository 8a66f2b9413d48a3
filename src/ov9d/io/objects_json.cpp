#include "ov9d/io/objects_json.h"

#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/json_fields.h"

namespace ov9d {

std::map<int, std::string> read_object_categories(const std::string& root) {
    std::map<int, std::string> categories;
    DatasetLayout layout;
    layout.root = root;
    const std::string path = layout.objects_json();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return categories;
    const Json objects = read_json(path);
    for (const auto& [id, entry] : id_keyed_entries(objects, path, "obj_id")) {
        if (!entry->is_object() || !entry->contains("category") ||
            !(*entry)["category"].is_string())
            throw Error(path, "obj " + std::to_string(id) + ": expected {\"category\": \"…\", …}");
        categories[id] = (*entry)["category"].get<std::string>();
    }
    return categories;
}

}  // namespace ov9d
