// Object sets: which meshes make a dataset, with their names, categories and units.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ov9d/mesh/mesh_unit.h"

namespace ov9d {

struct ObjectEntry {
    std::string name;       // unique in the set, e.g. "bottle_001"
    std::string category;   // e.g. "bottle"
    std::string mesh;       // path as written in the manifest (relative to it) or found
    std::string mesh_path;  // resolved path to open
    // Given by the manifest (unit or scale_to_mm) or a tree's --unit; empty: the file's own unit,
    // or millimetres for a file that declares none.
    std::optional<double> scale_to_mm;
    std::string scale_source;  // "manifest unit", "manifest scale_to_mm", "--unit m"

    UnitRequest unit_request() const { return {scale_to_mm, scale_source}; }
};

struct ObjectSet {
    std::string source;  // manifest file or tree root
    std::vector<ObjectEntry> objects;
};

// Millimetres per unit for "mm", "cm", "m"; throws ov9d::Error on anything else.
double unit_scale_to_mm(const std::string& unit);

// OmniObject3D names objects <category>_<NNN>: the category is the name without a trailing
// "_<digits>" ("toy_truck_012" → "toy_truck"); any other name is its own category
// ("coffee_mug" → "coffee_mug"). The one rule for object sets and `render frame`.
std::string category_of_object_name(const std::string& name);

// Reads an `objectset.json` manifest:
//   {"objects": [{"name": "bottle_001", "category": "bottle", "mesh": "bottle_001/fuze.obj",
//                 "unit": "m"}, ...]}
// `unit` is mm, cm or m, or `scale_to_mm` gives the factor; without either, the unit the mesh
// file declares (glTF, COLLADA, FBX, AMF) or else millimetres. Mesh paths are relative
// to the manifest and must stay inside its folder. Duplicate names, missing meshes, unknown units
// and unknown keys throw ov9d::Error. `category` defaults to category_of_object_name(name).
ObjectSet read_object_set_manifest(const std::string& manifest_path);

// Discovers an OmniObject3D-style tree `<root>/<category>/<object_id>/…/<mesh file>` (e.g.
// raw_scans/bottle/bottle_001/Scan/Scan.obj), in `unit` if given, else each file's own unit (mm
// for files that declare none).
ObjectSet discover_object_tree(const std::string& root, const UnitRequest& unit = {});

// A manifest file, a folder holding objectset.json, or a tree to discover. `unit` applies to a
// discovered tree only; a manifest gives each object's unit itself.
ObjectSet open_object_set(const std::string& path, const UnitRequest& unit = {});

// Mesh file extensions ov9d loads (lower case, with the dot).
bool is_mesh_file(const std::string& path);

}  // namespace ov9d
