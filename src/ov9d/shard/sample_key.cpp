#include "ov9d/shard/sample_key.h"

#include "ov9d/core/error.h"
#include "ov9d/io/bop_images.h"

namespace ov9d {

std::string image_sample_key(const std::string& scene, int im_id) {
    return scene + "_" + bop_image_stem(im_id);
}

std::string instance_sample_key(const std::string& scene, int im_id, int gt_index) {
    return scene + "_" + bop_instance_stem(im_id, gt_index);
}

void check_scene_name_for_keys(const std::string& scene) {
    if (scene.empty()) throw Error("", "a scene with an empty name cannot make sample keys");
    for (unsigned char c : scene)
        if (c == '.' || c == '/' || c == '"' || c == '\\' || c <= ' ' || c == 0x7f)
            throw Error(
                scene,
                "a scene name with a '.', '/', '\"', '\\', space or control character cannot "
                "make WebDataset sample keys (a loader cuts names at the first dot)");
}

}  // namespace ov9d
