// `ov9d vis`: for chosen images, the RGB with the ground-truth 3D boxes (green) and the
// predicted ones (blue) and their axes, beside the ground-truth NOCS map and the predicted one,
// as the paper's figures show them; and a contact sheet per scene.
#pragma once

#include <string>
#include <vector>

namespace ov9d {

struct VisJob {
    std::string dataset;
    std::string predictions;  // predictions.json; "" = ground truth only
    // Predicted NOCS maps (PRED/[<split>/]<scene>/nocs/<im>_<gt>.png|.exr|.npy); "" = the NOCS
    // the predicted pose implies for the observed depth.
    std::string pred_nocs;
    std::string out;
    std::vector<std::string> scenes;  // scene folder names; empty = every scene
    std::vector<int> im_ids;          // empty = the first max_images of each scene
    int max_images = 8;
};

struct VisReport {
    int images = 0;
    std::vector<std::string> files;           // one PNG per image
    std::vector<std::string> contact_sheets;  // one per scene
};

// Writes OUT/[<split>/]<scene>/<im_id:06d>.png and OUT/[<split>/]<scene>/contact_sheet.png.
// Throws ov9d::Error on unreadable input; a chosen scene or image that does not exist is one.
VisReport visualize_dataset(const VisJob& job);

}  // namespace ov9d
