#include "ov9d/mesh/object_summary.h"

#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"

namespace ov9d {

ObjectSummary summarize_object(const ObjectEntry& entry) {
    Model model = load_model(entry.mesh_path, entry.unit_request());
    ObjectSummary s;
    s.name = entry.name;
    s.category = entry.category;
    s.mesh = entry.mesh;
    s.vertices = model.mesh.positions.size();
    s.triangles = model.mesh.triangles.size();
    s.textured = model.mesh.textured();
    s.bbox_min_mm = model.info.bbox_min_mm;
    s.bbox_size_mm = model.info.bbox_size_mm;
    s.diameter_mm = model.info.diameter_mm;
    s.unit = model.unit;
    return s;
}

}  // namespace ov9d
