// models_info.json against the models themselves: each models/obj_XXXXXX.ply is loaded and its
// bounding box and diameter recomputed (as bop_toolkit's calc_model_info does).
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <set>
#include <system_error>

#include <tbb/parallel_for.h>

#include "ov9d/check/check_inputs.h"
#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"

namespace ov9d::check_detail {

namespace {

namespace fs = std::filesystem;

std::string mm(double x) {
    char s[32];
    std::snprintf(s, sizeof s, "%.4f", x);
    return s;
}

void compare_with_info(const ObjectInfo& info, const Mesh& mesh, const std::string& info_path,
                       FindingList* findings) {
    Eigen::Vector3d min, size;
    bounding_box(mesh.positions, &min, &size);
    const double diameter_mm = diameter(mesh.positions);
    const std::string obj = "obj " + std::to_string(info.obj_id) + ": ";
    // The files print 6–17 digits; 1e-4 of the object plus a micrometre is far below any real
    // disagreement and far above printing noise.
    const double box_tolerance = 1e-4 * diameter_mm + 1e-3;
    static const char* kAxes[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        if (!(std::abs(info.bbox_min_mm[k] - min[k]) <= box_tolerance))
            findings->error("models_info", info_path, -1, -1,
                            obj + "min_" + kAxes[k] + " is " + mm(info.bbox_min_mm[k]) +
                                ", the model's is " + mm(min[k]) + " mm");
        if (!(std::abs(info.bbox_size_mm[k] - size[k]) <= box_tolerance))
            findings->error("models_info", info_path, -1, -1,
                            obj + "size_" + kAxes[k] + " is " + mm(info.bbox_size_mm[k]) +
                                ", the model's is " + mm(size[k]) + " mm");
    }
    if (!(std::abs(info.diameter_mm - diameter_mm) <= 1e-3 * diameter_mm + 1e-9))
        findings->error("models_info", info_path, -1, -1,
                        obj + "diameter is " + mm(info.diameter_mm) + ", the model's is " +
                            mm(diameter_mm) + " mm");
}

}  // namespace

void check_used_objects(const DatasetData& dataset, const std::map<int, std::string>& used,
                        FindingList* findings) {
    for (const auto& [obj_id, where] : used)
        if (dataset.has_models_info && !dataset.models_info.count(obj_id))
            findings->error(
                "models_info", dataset.models_info_path, -1, -1,
                "obj " + std::to_string(obj_id) + " has no entry; " + where + " uses it");
}

void check_models(const DatasetData& dataset, const std::map<int, std::string>& used,
                  FindingList* findings, int* models_checked) {
    std::set<int> ids;
    for (const auto& [obj_id, where] : used) ids.insert(obj_id);
    for (const auto& [obj_id, info] : dataset.models_info) ids.insert(obj_id);
    const std::vector<int> obj_ids(ids.begin(), ids.end());
    std::vector<FindingList> per_model(obj_ids.size());
    std::vector<int> loaded(obj_ids.size(), 0);

    if (dataset.options.on_phase) dataset.options.on_phase("models", obj_ids.size());
    tbb::parallel_for(size_t(0), obj_ids.size(), [&](size_t i) {
        const int obj_id = obj_ids[i];
        const std::string path = dataset.layout.model_path(obj_id);
        FindingList& out = per_model[i];
        std::error_code ec;
        const auto use = used.find(obj_id);
        if (!fs::is_regular_file(path, ec)) {
            if (use != used.end())
                out.error("files", path, -1, -1,
                          "missing; obj " + std::to_string(obj_id) + " is used in " + use->second);
            else
                out.warning("files", path, -1, -1,
                            "missing; obj " + std::to_string(obj_id) + " is in models_info.json");
        } else {
            try {
                const Mesh mesh = load_mesh(path);
                loaded[i] = 1;
                const auto info = dataset.models_info.find(obj_id);
                if (info != dataset.models_info.end())
                    compare_with_info(info->second, mesh, dataset.models_info_path, &out);
            } catch (const Error& e) {
                out.error("decode", path, -1, -1, e.reason());
            } catch (const std::exception& e) {
                out.error("decode", path, -1, -1, e.what());
            }
        }
        if (dataset.options.on_item) dataset.options.on_item();
    });
    for (size_t i = 0; i < obj_ids.size(); ++i) {
        *models_checked += loaded[i];
        for (Finding& f : per_model[i].items()) findings->items().push_back(std::move(f));
    }
}

}  // namespace ov9d::check_detail
