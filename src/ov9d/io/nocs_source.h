// Where the NOCS of an instance comes from: the dataset's own maps (the oracle) or a network's
// predictions, one full-frame file per instance.
#pragma once

#include <string>

#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/nocs_image.h"

namespace ov9d {

// PRED/[<split>/]<scene>/nocs/<im_id:06d>_<gt_index:06d>.{png,exr,npy}: the first that exists,
// trying the split folder first. Returns "" when there is none.
std::string find_predicted_nocs(const std::string& pred_root, const std::string& split,
                                const std::string& scene, int im_id, int gt_index);

// A prediction by its extension: .png (16-bit RGB, docs/conventions.md's encoding), .exr (float
// RGB) or .npy (H×W×3 float32/float64). Unlike the dataset readers, non-finite values are kept
// (only the ones under the mask matter, and observe_instance counts them). Throws ov9d::Error
// naming the file on an unreadable or misshapen file.
NocsImage read_predicted_nocs(const std::string& path);

// The dataset's NOCS map of one image (nocs/<im_id:06d>.png), as floats.
NocsImage read_dataset_nocs(const DatasetLayout& layout, const std::string& split,
                            const std::string& scene, int im_id);

}  // namespace ov9d
