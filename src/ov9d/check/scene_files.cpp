// Reading a dataset's JSON files for the checks: entry by entry, so one broken pose costs one
// instance, not the scene.
#include <algorithm>
#include <filesystem>
#include <set>
#include <system_error>

#include "ov9d/check/check_inputs.h"
#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/json_fields.h"

namespace ov9d::check_detail {

namespace fs = std::filesystem;

namespace {

bool is_file(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

bool is_folder(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec);
}

std::optional<Json> read_json_finding(const std::string& path, const char* check,
                                      FindingList* findings) {
    try {
        return read_json(path);
    } catch (const Error& e) {
        findings->error(check, path, -1, -1, e.reason());
    }
    return std::nullopt;
}

// id → entry of a top-level object keyed by image ids; a finding and nullopt if the keys are
// wrong.
std::optional<std::map<int, const Json*>> entries_or_finding(const Json& json,
                                                             const std::string& path,
                                                             const char* check, const char* id_name,
                                                             FindingList* findings) {
    try {
        return id_keyed_entries(json, path, id_name);
    } catch (const Error& e) {
        findings->error(check, path, -1, -1, e.reason());
    }
    return std::nullopt;
}

// scene_gt.json / scene_gt_info.json: im_id → list of instances, each parsed alone. The
// context passed to the parser is empty: the finding carries im and gt itself.
// nullopt when the file is not an object keyed by image ids.
template <typename T, typename Parse>
std::optional<std::map<int, std::optional<std::vector<std::optional<T>>>>> parse_instance_lists(
    const Json& json, const std::string& path, const char* check, FindingList* findings,
    Parse parse) {
    const auto entries = entries_or_finding(json, path, check, "image id", findings);
    if (!entries) return std::nullopt;
    std::map<int, std::optional<std::vector<std::optional<T>>>> out;
    for (const auto& [im_id, entry] : *entries) {
        if (!entry->is_array()) {
            findings->error(check, path, im_id, -1,
                            "is " + describe_json_type(*entry) + ", expected a list of instances");
            out[im_id] = std::nullopt;
            continue;
        }
        std::vector<std::optional<T>> list;
        for (size_t g = 0; g < entry->size(); ++g) {
            try {
                list.push_back(parse((*entry)[g], path));
            } catch (const Error& e) {
                findings->error(check, path, im_id, int(g), e.reason());
                list.push_back(std::nullopt);
            }
        }
        out[im_id] = std::move(list);
    }
    return out;
}

void read_scene_camera_file(SceneData* scene, FindingList* findings) {
    const std::string path = scene->file("scene_camera.json");
    if (!is_file(path)) {
        findings->error("files", path, -1, -1,
                        "missing: without it no image's intrinsics or depth scale are known");
        return;
    }
    const std::optional<Json> json = read_json_finding(path, "scene_camera", findings);
    if (!json) return;
    const auto entries = entries_or_finding(*json, path, "scene_camera", "image id", findings);
    if (!entries) return;
    scene->has_cameras = true;
    for (const auto& [im_id, entry] : *entries) {
        try {
            SceneCamera camera = scene_camera_from_json(*entry, path, "");
            const double fx = camera.K(0, 0), fy = camera.K(1, 1);
            if (!(fx > 0 && fy > 0))
                throw Error(path, "cam_K has fx = " + python_float_repr(fx) +
                                      ", fy = " + python_float_repr(fy) + ", expected > 0");
            scene->cameras[im_id] = std::move(camera);
        } catch (const Error& e) {
            findings->error("scene_camera", path, im_id, -1, e.reason());
            scene->cameras[im_id] = std::nullopt;
        }
    }
}

void read_scene_gt_file(SceneData* scene, FindingList* findings) {
    const std::string path = scene->file("scene_gt.json");
    if (!is_file(path)) {
        findings->info("files", path, "absent: only the images themselves are checked");
        return;
    }
    const std::optional<Json> json = read_json_finding(path, "scene_gt", findings);
    if (!json) return;
    auto gt = parse_instance_lists<SceneGtInstance>(
        *json, path, "scene_gt", findings, [](const Json& entry, const std::string& source) {
            return scene_gt_instance_from_json(entry, source, "");
        });
    if (!gt) return;
    scene->has_gt = true;
    scene->gt = std::move(*gt);
}

void read_scene_gt_info_file(SceneData* scene, FindingList* findings) {
    const std::string path = scene->file("scene_gt_info.json");
    if (!is_file(path)) {
        if (scene->has_gt)
            findings->warning("files", path, -1, -1,
                              "missing: px counts, boxes and visib_fract are not checked");
        return;
    }
    const std::optional<Json> json = read_json_finding(path, "scene_gt_info", findings);
    if (!json) return;
    auto gt_info = parse_instance_lists<SceneGtInfo>(
        *json, path, "scene_gt_info", findings, [](const Json& entry, const std::string& source) {
            return scene_gt_info_from_json(entry, source, "");
        });
    if (!gt_info) return;
    scene->has_gt_info = true;
    scene->gt_info = std::move(*gt_info);
}

// Images of scene_gt.json need an entry in scene_camera.json (and scene_gt_info.json) with
// the same number of instances; the other way round it is only odd.
void check_ids(SceneData* scene, FindingList* findings) {
    std::set<int> ids;
    for (const auto& [im_id, entry] : scene->gt) ids.insert(im_id);
    for (const auto& [im_id, entry] : scene->cameras) ids.insert(im_id);
    scene->im_ids.assign(ids.begin(), ids.end());

    const std::string camera_path = scene->file("scene_camera.json");
    const std::string gt_path = scene->file("scene_gt.json");
    const std::string info_path = scene->file("scene_gt_info.json");
    for (const auto& [im_id, entries] : scene->gt) {
        if (scene->has_cameras && !scene->cameras.count(im_id))
            findings->error("ids", camera_path, im_id, -1,
                            "no entry for this image, which scene_gt.json lists");
        if (!scene->has_gt_info) continue;
        const auto info = scene->gt_info.find(im_id);
        if (info == scene->gt_info.end()) {
            findings->error("ids", info_path, im_id, -1,
                            "no entry for this image, which scene_gt.json lists");
        } else if (entries && info->second && entries->size() != info->second->size()) {
            findings->error("ids", info_path, im_id, -1,
                            "has " + std::to_string(info->second->size()) +
                                " instances, scene_gt.json has " + std::to_string(entries->size()));
        }
    }
    if (scene->has_gt)
        for (const auto& [im_id, camera] : scene->cameras)
            if (!scene->gt.count(im_id))
                findings->warning("ids", gt_path, im_id, -1,
                                  "no entry for this image, which scene_camera.json lists");
    for (const auto& [im_id, info] : scene->gt_info)
        if (scene->has_gt && !scene->gt.count(im_id))
            findings->warning("ids", info_path, im_id, -1,
                              "has an entry for an image that scene_gt.json does not list");
}

// A file in rgb/ (or gray/) named like an image id that no JSON file lists.
void check_unreferenced_images(const SceneData& scene, FindingList* findings) {
    if (scene.color_folder.empty()) return;
    const std::set<int> ids(scene.im_ids.begin(), scene.im_ids.end());
    std::error_code ec;
    fs::directory_iterator it(scene.file(scene.color_folder), ec), end;
    std::vector<std::pair<int, std::string>> unreferenced;
    for (; !ec && it != end; it.increment(ec)) {
        const std::string stem = it->path().stem().string();
        if (stem.empty() || stem.size() > 9 ||
            !std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; }))
            continue;
        const int im_id = std::stoi(stem);
        if (!ids.count(im_id)) unreferenced.emplace_back(im_id, it->path().string());
    }
    for (const auto& [im_id, path] : unreferenced)
        findings->warning("files", path, im_id, -1,
                          "not listed in scene_gt.json or scene_camera.json");
}

}  // namespace

std::vector<std::pair<std::string, std::string>> find_scene_dirs(const std::string& root) {
    return list_scene_dirs(root);
}

DatasetData read_dataset_files(const std::string& root, const CheckOptions& options,
                               FindingList* findings) {
    DatasetData data;
    data.root = root;
    data.layout.root = root;
    data.options = options;
    const std::string camera_path = data.layout.camera_json();
    if (is_file(camera_path)) {
        try {
            data.camera = read_camera_json(camera_path);
        } catch (const Error& e) {
            findings->error("camera", e.file(), -1, -1, e.reason());
        }
    } else {
        findings->info("files", camera_path,
                       "absent: image sizes are checked against each other only");
    }

    data.models_info_path = data.layout.models_info_json();
    if (!is_file(data.models_info_path)) {
        findings->warning("files", data.models_info_path, -1, -1,
                          "missing: NOCS maps and models are not checked");
        return data;
    }
    const std::optional<Json> json =
        read_json_finding(data.models_info_path, "models_info", findings);
    if (!json) return data;
    const auto entries =
        entries_or_finding(*json, data.models_info_path, "models_info", "object id", findings);
    if (!entries) return data;
    data.has_models_info = true;
    for (const auto& [obj_id, entry] : *entries) {
        try {
            ObjectInfo info = models_info_entry_from_json(*entry, data.models_info_path,
                                                          "obj " + std::to_string(obj_id));
            info.obj_id = obj_id;
            data.models_info.emplace(obj_id, std::move(info));
        } catch (const Error& e) {
            findings->error("models_info", e.file(), -1, -1, e.reason());
        }
    }
    return data;
}

SceneData read_scene(const std::string& root, const std::string& split, const std::string& name,
                     const DatasetData& dataset, FindingList* findings) {
    SceneData scene;
    scene.layout = dataset.layout;
    scene.split = split;
    scene.name = name;
    scene.key = split.empty() ? name : split + "/" + name;
    scene.path = scene.layout.scene_dir(split, name);
    if (is_folder(scene.file("rgb"))) {
        scene.color_folder = "rgb";
    } else if (is_folder(scene.file("gray"))) {
        scene.color_folder = "gray";
    } else {
        findings->info("files", scene.file("rgb"), "absent (and no gray/): no colour images");
    }
    scene.has_depth = is_folder(scene.file("depth"));
    scene.has_mask = is_folder(scene.file("mask"));
    scene.has_mask_visib = is_folder(scene.file("mask_visib"));
    scene.has_nocs = is_folder(scene.file("nocs"));
    if (!scene.has_depth)
        findings->info("files", scene.file("depth"), "absent: depth and NOCS are not checked");
    if (!scene.has_mask)
        findings->info("files", scene.file("mask"),
                       "absent: mask_visib ⊆ mask, px_count_valid and bbox_obj are not checked");
    if (!scene.has_mask_visib)
        findings->info("files", scene.file("mask_visib"),
                       "absent: visible counts, boxes and NOCS are not checked");
    if (scene.has_nocs && !scene.has_mask_visib)
        findings->warning(
            "files", scene.file("nocs"), -1, -1,
            "is not checked: it needs mask_visib/ to know which object a pixel shows");

    read_scene_camera_file(&scene, findings);
    read_scene_gt_file(&scene, findings);
    read_scene_gt_info_file(&scene, findings);
    check_ids(&scene, findings);
    check_unreferenced_images(scene, findings);
    return scene;
}

}  // namespace ov9d::check_detail
