// The checks of one gt instance of one image: its masks against each other and the depth, its
// scene_gt_info entry against the masks, its pose. Internal to src/ov9d/check/.
#pragma once

#include <string>

#include "ov9d/check/check_inputs.h"
#include "ov9d/io/bop_images.h"

namespace ov9d::check_detail {

// The decoded images an instance's checks read; nullptr when absent, broken or of another size
// (that was a finding already).
struct InstanceImages {
    const MaskImage* mask = nullptr;
    const MaskImage* mask_visib = nullptr;
    const DepthImage* depth = nullptr;
    std::string mask_path, mask_visib_path, depth_path;
};

// mask_visib ⊆ mask; depth > 0 wherever mask_visib is set (a warning with allow_depth_holes).
void check_masks(const InstanceImages& images, bool allow_depth_holes, int im_id, int gt_index,
                 FindingList* findings);

// px_count_visib, bbox_visib, px_count_valid, px_count_all, visib_fract and bbox_obj as
// bop_toolkit's calc_gt_info defines them, as far as the in-image masks tell.
void check_gt_info(const SceneGtInfo& info, const std::string& info_path,
                   const InstanceImages& images, int im_id, int gt_index, FindingList* findings);

// Finite, a rotation, the model origin in front of the camera. False if the pose is unusable.
bool check_pose(const SceneGtInstance& gt, const std::string& gt_path, int im_id, int gt_index,
                FindingList* findings);

}  // namespace ov9d::check_detail
