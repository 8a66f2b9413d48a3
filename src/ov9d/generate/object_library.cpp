#include "ov9d/generate/object_library.h"

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/core/stopwatch.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/symmetry/annotation_file.h"

namespace ov9d {

Json objects_entry(const ObjectEntry& entry, const Model& model) {
    return {{"name", entry.name},
            {"category", entry.category},
            {"mesh", entry.mesh},
            {"scale_to_mm", model.unit.mm_per_unit},  // the file's own unit, or the one given
            {"symmetry_class", symmetry_class_name(model.info.symmetry_class())}};
}

ObjectLibrary::ObjectLibrary(const EmbreeDevice& device, ObjectSet set, std::string annotations,
                             bool strict)
    : device_(device),
      set_(std::move(set)),
      annotations_(std::move(annotations)),
      strict_(strict),
      loaded_(set_.objects.size()),
      tried_(set_.objects.size(), false) {}

const LoadedObject* ObjectLibrary::get(int index) {
    if (index < 0 || index >= size())
        throw Error(set_.source, "no object " + std::to_string(index));
    if (tried_[size_t(index)]) return loaded_[size_t(index)].get();
    tried_[size_t(index)] = true;
    const ObjectEntry& entry = set_.objects[size_t(index)];
    const auto start = SteadyClock::now();
    try {
        auto object = std::make_unique<LoadedObject>();
        object->model = load_model(entry.mesh_path, entry.unit_request());
        if (!(object->model.info.diagonal_mm() > 0))
            throw Error(entry.mesh_path, "has a degenerate (zero-size) bounding box");
        object->model.info.obj_id = index + 1;  // the set's order, whatever a scene draws
        object->model.info.name = entry.name;
        object->model.info.category = entry.category;
        apply_reviewed_annotation_file(annotations_, entry.name, &object->model.info);
        object->shape = std::make_unique<ShapeBvh>(device_, object->model.mesh);
        loaded_[size_t(index)] = std::move(object);
    } catch (const Error& e) {
        if (strict_) throw;
        warn(e.file(), e.reason() + " — object " + entry.name + " skipped");
        broken_.emplace_back(entry.name, e.what());
    }
    load_s_ += seconds_since(start);
    return loaded_[size_t(index)].get();
}

}  // namespace ov9d
