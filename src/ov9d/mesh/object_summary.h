// What `ov9d info` reports of one object: its mesh's size and its canonical models_info.
#pragma once

#include <string>

#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh_unit.h"
#include "ov9d/mesh/object_set.h"

namespace ov9d {

struct ObjectSummary {
    std::string name;
    std::string category;
    std::string mesh;  // path as the set names it
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    bool textured = false;
    Vec3 bbox_min_mm = Vec3::Zero();  // canonical: model frame, origin at the bbox centre
    Vec3 bbox_size_mm = Vec3::Zero();
    double diameter_mm = 0.0;
    UnitChoice unit;  // the scale the mesh was read in, and why
};

// Loads and canonicalises the entry's mesh; throws ov9d::Error if it cannot.
ObjectSummary summarize_object(const ObjectEntry& entry);

}  // namespace ov9d
