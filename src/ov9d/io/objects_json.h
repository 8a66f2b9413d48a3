// objects.json (ov9d's and OO3D-9D's per-dataset object list): obj_id → name, category, …
#pragma once

#include <map>
#include <string>

namespace ov9d {

// obj_id → category of `<root>/objects.json`; empty when the file does not exist. Throws
// ov9d::Error naming the file when it is not an object of {"category": "…"} entries keyed by
// obj_id.
std::map<int, std::string> read_object_categories(const std::string& root);

}  // namespace ov9d
