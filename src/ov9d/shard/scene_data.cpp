#include "ov9d/shard/scene_data.h"

#include <filesystem>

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
        throw Error(
            layout(im_id).scene_file(split, name, "scene_gt_info.json"),
            "im " + std::to_string(im_id) + ": no entry for gt " + std::to_string(gt_index));
    return it->second[size_t(gt_index)];
}

const DatasetLayout& SceneData::layout(int im_id) const {
    const auto it = root_of_image.find(im_id);
    return roots[it == root_of_image.end() ? 0 : size_t(it->second)];
}

SceneData read_scene_data(const DatasetLayout& layout, const std::string& split,
                          const std::string& name) {
    SceneData scene;
    scene.split = split;
    scene.name = name;
    scene.cameras = read_scene_camera(layout.scene_file(split, name, "scene_camera.json"));
    const std::string gt_path = layout.scene_file(split, name, "scene_gt.json");
    scene.gt = read_scene_gt(gt_path);
    scene.gt_info = read_scene_gt_info(layout.scene_file(split, name, "scene_gt_info.json"));
    for (const auto& [im_id, camera] : scene.cameras) {
        scene.im_ids.push_back(im_id);
        scene.root_of_image[im_id] = 0;
    }
    for (const auto& [im_id, instances] : scene.gt)
        if (!scene.cameras.count(im_id))
            throw Error(gt_path, "im " + std::to_string(im_id) + " is not in scene_camera.json");
    scene.roots = {layout};
    return scene;
}

SceneData read_scene_data(const std::vector<DatasetLayout>& roots, const std::string& split,
                          const std::string& name) {
    SceneData scene;
    for (const DatasetLayout& root : roots) {
        std::error_code ec;
        if (!std::filesystem::is_directory(root.scene_dir(split, name), ec)) continue;
        SceneData part = read_scene_data(root, split, name);
        if (scene.roots.empty()) {
            scene = std::move(part);
            continue;
        }
        const int index = int(scene.roots.size());
        scene.roots.push_back(root);
        for (const auto& [im_id, camera] : part.cameras) {
            const auto [it, fresh] = scene.root_of_image.emplace(im_id, index);
            if (!fresh)
                throw Error(root.scene_dir(split, name),
                            "has image " + std::to_string(im_id) + ", as does " +
                                scene.roots[size_t(it->second)].scene_dir(split, name) +
                                ": the roots are not the units of one job");
            scene.cameras[im_id] = camera;
        }
        scene.gt.insert(part.gt.begin(), part.gt.end());
        scene.gt_info.insert(part.gt_info.begin(), part.gt_info.end());
    }
    if (scene.roots.empty())
        throw Error(roots.empty() ? "" : roots.front().scene_dir(split, name), "no such scene");
    scene.im_ids.clear();
    for (const auto& [im_id, camera] : scene.cameras) scene.im_ids.push_back(im_id);
    return scene;
}

}  // namespace ov9d
