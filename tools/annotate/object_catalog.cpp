#include "object_catalog.h"

#include <filesystem>
#include <set>

#include "ov9d/core/error.h"
#include "ov9d/symmetry/annotation_file.h"

namespace ov9d::annotate {

std::vector<CatalogEntry> read_catalog(const ObjectSet& set, const std::string& annotations_dir) {
    std::vector<CatalogEntry> catalog;
    for (const ObjectEntry& object : set.objects) {
        CatalogEntry e;
        e.name = object.name;
        e.category = object.category;
        e.status = "none";
        const std::string path =
            (std::filesystem::path(annotations_dir) / (object.name + ".json")).string();
        std::error_code ec;
        if (std::filesystem::exists(path, ec)) {
            try {
                const SymmetryAnnotation a = read_symmetry_annotation(path);
                e.status = annotation_status_name(a.status);
                e.symmetry_class = symmetry_class_name(a.symmetry_class());
                e.approximate = a.approximate;
                e.texture_breaks = a.proposal && a.proposal->texture_breaks;
                e.revision = a.revision;
            } catch (const Error& err) {
                e.status = "unreadable";
                e.problem = err.reason();
            }
        }
        catalog.push_back(e);
    }
    return catalog;
}

Json catalog_json(const std::vector<CatalogEntry>& catalog, const std::string& status,
                  const std::string& category) {
    Json objects = Json::array();
    Json counts = {{"proposed", 0}, {"accepted", 0}, {"rejected", 0},
                   {"edited", 0},   {"none", 0},     {"unreadable", 0}};
    std::set<std::string> categories;
    for (const CatalogEntry& e : catalog) {
        counts[e.status] = counts[e.status].get<int>() + 1;
        categories.insert(e.category);
        if ((!status.empty() && e.status != status) ||
            (!category.empty() && e.category != category))
            continue;
        Json o = {{"name", e.name},
                  {"category", e.category},
                  {"status", e.status},
                  {"class", e.symmetry_class},
                  {"approximate", e.approximate},
                  {"texture_breaks", e.texture_breaks},
                  {"revision", e.revision}};
        if (!e.problem.empty()) o["problem"] = e.problem;
        objects.push_back(o);
    }
    return {{"objects", objects},
            {"counts", counts},
            {"categories", Json(std::vector<std::string>(categories.begin(), categories.end()))},
            {"total", catalog.size()}};
}

}  // namespace ov9d::annotate
