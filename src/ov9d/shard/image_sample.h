// The sample of one image (`--samples image`): the dataset's own image files byte for byte, its
// masks as COCO RLE, and its per-image annotations as bop_toolkit's imagewise JSON files.
#pragma once

#include <string>
#include <vector>

#include "ov9d/io/bop_json.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/shard/dataset_objects.h"
#include "ov9d/shard/scene_data.h"
#include "ov9d/shard/shard_sample.h"

namespace ov9d {

// What every sample of a dataset shares; the files of an image are at its scene's layout(im_id).
struct SampleSource {
    const DatasetObjects* objects = nullptr;
    int width = 0, height = 0;  // the images' size, from camera.json
};

// Reads the image's files and builds its sample; throws ov9d::Error naming a file that is
// missing or unreadable, or a mask whose size differs from camera.json's.
ShardSample image_sample(const SampleSource& source, const SceneData& scene, int im_id);

// The JSON members, shared with instance samples.
// camera.json: the image's scene_camera.json entry with the image size ("width", "height").
Json image_camera_json(const SceneCamera& camera, int width, int height);
// gt9d.json's entry of an instance: obj_id, name, category, class_id, R (row-major) and t (mm)
// of cam_from_model for the bounding-box centre, size (mm), symmetry_class and BOP's symmetries.
Json gt9d_entry(const SceneGtInstance& instance, const ShardObject& object);
// A member in bop_toolkit's save_json layout.
ShardMember json_member(const std::string& suffix, const Json& value);

}  // namespace ov9d
