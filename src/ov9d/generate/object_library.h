// The canonical models of an object set, loaded the first time a scene needs them and kept, with
// their BVHs, for every later scene: a multi-object dataset draws the same objects again and
// again. Not thread-safe: load from one thread, then render from many.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ov9d/io/bop_json.h"
#include "ov9d/mesh/model.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/shape_bvh.h"

namespace ov9d {

// objects.json's entry of a set's object: name, category, mesh (as the set gives it), the scale
// it was read at and its symmetry class.
Json objects_entry(const ObjectEntry& entry, const Model& model);

struct LoadedObject {
    Model model;  // info.obj_id = its index in the set + 1, name, category, symmetries
    std::unique_ptr<ShapeBvh> shape;
};

class ObjectLibrary {
  public:
    // `annotations`: symmetry annotation folder ("" = none); `strict`: a broken mesh throws
    // instead of being skipped (and named in broken()).
    ObjectLibrary(const EmbreeDevice& device, ObjectSet set, std::string annotations, bool strict);
    ObjectLibrary(const ObjectLibrary&) = delete;
    ObjectLibrary& operator=(const ObjectLibrary&) = delete;

    const ObjectSet& set() const { return set_; }
    const ObjectEntry& entry(int index) const { return set_.objects.at(size_t(index)); }
    int size() const { return int(set_.objects.size()); }
    // Object `index`, loaded now if it was not; nullptr when its mesh is broken (warned once).
    const LoadedObject* get(int index);
    // Name and error of each object that failed to load, in the order they failed.
    const std::vector<std::pair<std::string, std::string>>& broken() const { return broken_; }
    double load_s() const { return load_s_; }

  private:
    const EmbreeDevice& device_;
    ObjectSet set_;
    std::string annotations_;
    bool strict_;
    std::vector<std::unique_ptr<LoadedObject>> loaded_;
    std::vector<bool> tried_;
    std::vector<std::pair<std::string, std::string>> broken_;
    double load_s_ = 0;
};

}  // namespace ov9d
