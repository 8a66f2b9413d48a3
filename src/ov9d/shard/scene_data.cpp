#include "ov9d/shard/scene_data.h"

#include "ov9d/core/error.h"

namespace ov9d {

const std::vector<SceneGtInstance>& SceneData::instances(int im_id) const {
    static const std::vector<SceneGtInstance> kNone;
    const auto it = gt.find(im_id);
    return it == gt.end() ? kNone : it->second;
}

const SceneGtInfo& SceneData::info(int im_id, int gt_index) const {
    const auto it = gt_info.find(im_id);
    if (it == gt_info.end() || gt_index >= int(it->second.size()))
        throw Error(gt_info_path, "im " + std::to_string(im_id) + ": no entry for gt " +
                                      std::to_string(gt_index));
    return it->second[size_t(gt_index)];
}

SceneData read_scene_data(const DatasetLayout& layout, const std::string& split,
                          const std::string& name) {
    SceneData scene;
    scene.split = split;
    scene.name = name;
    scene.cameras = read_scene_camera(layout.scene_file(split, name, "scene_camera.json"));
    const std::string gt_path = layout.scene_file(split, name, "scene_gt.json");
    scene.gt = read_scene_gt(gt_path);
    scene.gt_info_path = layout.scene_file(split, name, "scene_gt_info.json");
    scene.gt_info = read_scene_gt_info(scene.gt_info_path);
    for (const auto& [im_id, camera] : scene.cameras) scene.im_ids.push_back(im_id);
    for (const auto& [im_id, instances] : scene.gt)
        if (!scene.cameras.count(im_id))
            throw Error(gt_path, "im " + std::to_string(im_id) + " is not in scene_camera.json");
    return scene;
}

}  // namespace ov9d
