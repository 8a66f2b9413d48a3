// WebDataset sample keys, as bop_toolkit's BOP-webdataset names them: "{scene}_{im_id:06d}" for
// an image and, for an instance crop, "{scene}_{im_id:06d}_{gt_index:06d}". A WebDataset loader
// cuts a member name at its first dot into key and suffix, so a key must hold none.
#pragma once

#include <string>

namespace ov9d {

std::string image_sample_key(const std::string& scene, int im_id);
std::string instance_sample_key(const std::string& scene, int im_id, int gt_index);

// Throws ov9d::Error naming `scene` when it cannot start a key: empty, or holding a '.', '/',
// '"', '\\', a control character or a space (WebDataset and tar member names, and JSON keys
// written unescaped).
void check_scene_name_for_keys(const std::string& scene);

}  // namespace ov9d
