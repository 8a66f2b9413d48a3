#include "ov9d/io/nocs_source.h"

#include <cstdio>
#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/image_file.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/npy.h"

namespace fs = std::filesystem;

namespace ov9d {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string find_predicted_nocs(const std::string& pred_root, const std::string& split,
                                const std::string& scene, int im_id, int gt_index) {
    // A network's outputs mirror the dataset's layout, with or without its split folder.
    DatasetLayout predictions;
    predictions.root = pred_root;
    std::vector<std::string> splits;
    if (!split.empty()) splits.push_back(split);
    splits.push_back("");
    for (const std::string& s : splits)
        for (const char* ext : {".png", ".exr", ".npy"}) {
            std::error_code ec;
            const std::string p = predictions.instance_path(s, scene, "nocs", im_id, gt_index, ext);
            if (fs::is_regular_file(p, ec)) return p;
        }
    return "";
}

NocsImage read_predicted_nocs(const std::string& path) {
    if (ends_with(path, ".png")) return nocs_image_from_png(read_nocs_png(path));
    if (ends_with(path, ".exr")) return read_image_file<float>(path, "openexr", 3, "NOCS EXR");
    if (ends_with(path, ".npy")) {
        NpyArray a = read_npy(path);
        if (a.shape.size() != 3 || a.shape[2] != 3)
            throw Error(path, "a NOCS prediction must be an H×W×3 array");
        if (a.shape[0] > 65535 || a.shape[1] > 65535)
            throw Error(path, "a NOCS prediction larger than 65535 pixels a side");
        NocsImage image;
        image.height = int(a.shape[0]);
        image.width = int(a.shape[1]);
        image.channels = 3;
        image.pixels = std::move(a.data);
        return image;
    }
    throw Error(path, "a NOCS prediction must be .png, .exr or .npy");
}

NocsImage read_dataset_nocs(const DatasetLayout& layout, const std::string& split,
                            const std::string& scene, int im_id) {
    return nocs_image_from_png(read_nocs_png(layout.nocs_path(split, scene, im_id)));
}

}  // namespace ov9d
