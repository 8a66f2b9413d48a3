// One scene's annotations as the shard writer needs them, read once per scene and shared by
// the samples of its images (which may be built on several threads). A scene may come from
// several dataset roots, the work units of one job (`render --unit`), each holding some of its
// images: the scene is then their union, and each image is read from the root that holds it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset_layout.h"

namespace ov9d {

struct SceneData {
    std::string split, name;
    SceneCameras cameras;  // every image of the scene (BOP lists each in scene_camera.json)
    SceneGt gt;            // images without instances may be absent
    SceneGtInfos gt_info;
    std::vector<int> im_ids;  // ascending

    // The root that holds the image's files.
    const DatasetLayout& layout(int im_id) const;
    const std::vector<SceneGtInstance>& instances(int im_id) const;
    // The instance's gt_info entry; throws ov9d::Error naming the scene_gt_info.json of the
    // image's root when it is missing.
    const SceneGtInfo& info(int im_id, int gt_index) const;

    std::vector<DatasetLayout> roots;  // those holding some of the scene's images
    std::map<int, int> root_of_image;  // im_id → index in roots
};

// Reads scene_camera.json, scene_gt.json and scene_gt_info.json. Throws ov9d::Error naming the
// file that is missing or malformed, or scene_gt.json when it names an image scene_camera.json
// lacks.
SceneData read_scene_data(const DatasetLayout& layout, const std::string& split,
                          const std::string& name);
// The scene's union over the roots that have it (at least one must); throws ov9d::Error naming
// both roots when two hold the same image.
SceneData read_scene_data(const std::vector<DatasetLayout>& roots, const std::string& split,
                          const std::string& name);

}  // namespace ov9d
