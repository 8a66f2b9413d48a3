// The samples of one image's instances (`--samples instance`): each visible instance cropped as
// OV9D's loader crops it (shard/instance_crop.h), with the crop's intrinsics and box.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ov9d/shard/image_sample.h"
#include "ov9d/shard/instance_crop.h"

namespace ov9d {

// The keys of the instances the crop settings keep, from the annotations alone (no image is
// read): what a resumed run skips, and what --samples instance will write. The instances left
// out are counted by reason ("visib_fract", "box", "not visible") in *skipped when given.
std::vector<std::string> instance_sample_keys(const SceneData& scene, int im_id,
                                              const InstanceCropSettings& settings,
                                              std::map<std::string, long long>* skipped);

// One sample per kept instance, in gt order; throws ov9d::Error naming a file that is missing
// or unreadable.
std::vector<ShardSample> instance_samples(const SampleSource& source, const SceneData& scene,
                                          int im_id, const InstanceCropSettings& settings);

}  // namespace ov9d
