// The objects under review: the set's entries with the status their annotation file gives, as
// the index page lists and filters them.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ov9d/io/bop_json.h"
#include "ov9d/mesh/object_set.h"

namespace ov9d::annotate {

struct CatalogEntry {
    std::string name, category;
    std::string status;          // proposed / accepted / rejected / edited, "none" without a file,
                                 // "unreadable" for a file that does not parse
    std::string symmetry_class;  // of the file's symmetries ("" without one)
    bool approximate = false, texture_breaks = false;
    int revision = 0;
    std::string problem;  // why unreadable
};

// Every object of the set, in its order, read from `annotations_dir` now.
std::vector<CatalogEntry> read_catalog(const ObjectSet& set, const std::string& annotations_dir);

// {"objects": [...], "counts": {status: n}, "categories": [...], "total": N}, the objects
// filtered by `status` and `category` when not empty; counts are of the whole set.
Json catalog_json(const std::vector<CatalogEntry>& catalog, const std::string& status,
                  const std::string& category);

}  // namespace ov9d::annotate
