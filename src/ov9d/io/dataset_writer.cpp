#include "ov9d/io/dataset_writer.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <system_error>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

// Record file names are <im_id>.json; anything else in the folder (a temporary) is not one.
std::vector<int> recorded_frames(const fs::path& dir) {
    std::vector<int> ids;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return ids;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.size() != 11 || name.compare(6, 5, ".json") != 0) continue;
        if (!std::all_of(name.begin(), name.begin() + 6,
                         [](char c) { return c >= '0' && c <= '9'; }))
            continue;
        ids.push_back(std::stoi(name.substr(0, 6)));
    }
    std::sort(ids.begin(), ids.end());
    return ids;
}

}  // namespace

Json scene_meta_instance(const ObjectInfo& info) {
    Json instance = {{"obj_id", info.obj_id},
                     {"name", info.name},
                     {"category", info.category},
                     {"min_x", info.bbox_min_mm.x()},
                     {"min_y", info.bbox_min_mm.y()},
                     {"min_z", info.bbox_min_mm.z()},
                     {"size_x", info.bbox_size_mm.x()},
                     {"size_y", info.bbox_size_mm.y()},
                     {"size_z", info.bbox_size_mm.z()},
                     {"symmetries_discrete", Json::array()},
                     {"symmetries_continuous", Json::array()}};
    symmetries_to_json(info, &instance);
    return instance;
}

bool frame_done(const DatasetLayout& layout, const std::string& split, const std::string& scene,
                int im_id) {
    std::error_code ec;
    return fs::is_regular_file(layout.frame_record_path(split, scene, im_id), ec);
}

void write_frame(const DatasetLayout& layout, const std::string& split, const std::string& scene,
                 int im_id, const FrameImageFiles& images, const FrameRecord& record) {
    if (!images.rgb || !images.depth || !images.nocs ||
        images.masks.size() != images.masks_visib.size() ||
        images.masks.size() != record.gt.size() || record.gt.size() != record.gt_info.size() ||
        std::count(images.masks.begin(), images.masks.end(), nullptr) ||
        std::count(images.masks_visib.begin(), images.masks_visib.end(), nullptr))
        throw Error(layout.scene_dir(split, scene),
                    "frame " + std::to_string(im_id) + ": images and records do not match");
    const fs::path dir = layout.scene_dir(split, scene);
    for (const char* folder : {"rgb", "depth", "nocs", "mask", "mask_visib"})
        make_folders((dir / folder).string());
    write_rgb_image(layout.rgb_path(split, scene, im_id), *images.rgb);
    write_depth_png(layout.depth_path(split, scene, im_id), *images.depth);
    write_nocs_png(layout.nocs_path(split, scene, im_id), *images.nocs);
    for (size_t g = 0; g < images.masks.size(); ++g) {
        write_mask_png(layout.mask_path(split, scene, "mask", im_id, int(g)), *images.masks[g]);
        write_mask_png(layout.mask_path(split, scene, "mask_visib", im_id, int(g)),
                       *images.masks_visib[g]);
    }
    Json gt = Json::array(), gt_info = Json::array();
    for (const SceneGtInstance& instance : record.gt) gt.push_back(to_json(instance));
    for (const SceneGtInfo& info : record.gt_info) gt_info.push_back(to_json(info));
    const Json json = {{"scene_camera", to_json(record.camera)},
                       {"scene_gt", gt},
                       {"scene_gt_info", gt_info},
                       {"scene_meta", record.meta}};
    const std::string path = layout.frame_record_path(split, scene, im_id);
    make_folders(fs::path(path).parent_path().string());
    // Last: the record is what says the frame is done.
    write_file_atomic(path, dump_python_json(json) + "\n");
}

int write_scene_files(const DatasetLayout& layout, const std::string& split,
                      const std::string& scene) {
    const fs::path records = fs::path(layout.frame_record_path(split, scene, 0)).parent_path();
    SceneCameras cameras;
    SceneGt gt;
    SceneGtInfos gt_info;
    Json meta = Json::object();
    const std::vector<int> ids = recorded_frames(records);
    for (int im_id : ids) {
        const std::string path = layout.frame_record_path(split, scene, im_id);
        const Json json = read_json(path);
        const std::string context = "im " + std::to_string(im_id);
        if (!json.is_object() || !json.contains("scene_camera") || !json.contains("scene_gt") ||
            !json.contains("scene_gt_info") || !json.contains("scene_meta"))
            throw Error(path, "is not a frame record; delete it to render the frame again");
        cameras[im_id] = scene_camera_from_json(json["scene_camera"], path, context);
        for (const Json& g : json["scene_gt"])
            gt[im_id].push_back(scene_gt_instance_from_json(g, path, context));
        for (const Json& g : json["scene_gt_info"])
            gt_info[im_id].push_back(scene_gt_info_from_json(g, path, context));
        meta[std::to_string(im_id)] = json["scene_meta"];
    }
    if (ids.empty()) return 0;
    make_folders(layout.scene_dir(split, scene));
    write_scene_camera(layout.scene_file(split, scene, "scene_camera.json"), cameras);
    write_scene_gt_info(layout.scene_file(split, scene, "scene_gt_info.json"), gt_info);
    write_bop_json(layout.scene_file(split, scene, "scene_meta.json"), meta);
    write_scene_gt(layout.scene_file(split, scene, "scene_gt.json"), gt);
    return int(ids.size());
}

void write_object_record(const DatasetLayout& layout, const ObjectInfo& info,
                         const Json& objects_entry) {
    const std::string path = layout.object_record_path(info.obj_id);
    make_folders(fs::path(path).parent_path().string());
    const Json json = {{"models_info", models_info_entry_to_json(info)},
                       {"objects", objects_entry}};
    write_file_atomic(path, dump_python_json(json) + "\n");
}

Json read_object_record(const DatasetLayout& layout, int obj_id) {
    const std::string path = layout.object_record_path(obj_id);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return nullptr;
    const Json json = read_json(path);
    if (!json.is_object() || !json.contains("objects"))
        throw Error(path, "is not an object record");
    return json["objects"];
}

void write_dataset_root_files(const DatasetLayout& layout, const CameraJson& camera,
                              const std::vector<std::string>& class_list) {
    make_folders(layout.models_dir());
    write_camera_json(layout.camera_json(), camera);
    write_bop_json(layout.class_list_json(), Json(class_list));

    ModelsInfo models_info;
    Json objects = Json::object();
    const fs::path records = fs::path(layout.state_dir()) / "objects";
    for (int obj_id : recorded_frames(records)) {
        const std::string path = layout.object_record_path(obj_id);
        const Json json = read_json(path);
        if (!json.is_object() || !json.contains("models_info") || !json.contains("objects"))
            throw Error(path, "is not an object record; delete it to load the object again");
        ObjectInfo info =
            models_info_entry_from_json(json["models_info"], path, "obj " + std::to_string(obj_id));
        info.obj_id = obj_id;
        models_info[obj_id] = info;
        objects[std::to_string(obj_id)] = json["objects"];
    }
    write_bop_json(layout.objects_json(), objects);
    write_models_info(layout.models_info_json(), models_info);
    write_models_info(layout.models_info_with_symmetry_json(), models_info);
}

int remove_stale_temporaries(const std::string& folder) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return 0;
    // Collected first: removing entries while a recursive iterator walks them is unspecified.
    std::vector<fs::path> stale;
    for (auto it = fs::recursive_directory_iterator(folder, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code type_ec;
        if (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos &&
            it->is_regular_file(type_ec))
            stale.push_back(it->path());
    }
    int removed = 0;
    for (const fs::path& path : stale) {
        std::error_code rm;
        removed += fs::remove(path, rm) ? 1 : 0;
    }
    return removed;
}

}  // namespace ov9d
