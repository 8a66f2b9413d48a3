#include "ov9d/io/dataset_layout.h"

#include <filesystem>
#include <system_error>

#include "ov9d/io/bop_images.h"

namespace ov9d {

namespace fs = std::filesystem;

std::string DatasetLayout::camera_json() const {
    return (fs::path(root) / "camera.json").string();
}

std::string DatasetLayout::class_list_json() const {
    return (fs::path(root) / "class_list.json").string();
}

std::string DatasetLayout::objects_json() const {
    return (fs::path(root) / "objects.json").string();
}

std::string DatasetLayout::models_dir() const {
    return (fs::path(root) / "models").string();
}

std::string DatasetLayout::models_info_json() const {
    return (fs::path(root) / "models" / "models_info.json").string();
}

std::string DatasetLayout::models_info_with_symmetry_json() const {
    return (fs::path(root) / "models_info_with_symmetry.json").string();
}

std::string DatasetLayout::model_path(int obj_id) const {
    return (fs::path(root) / "models" / ("obj_" + bop_image_stem(obj_id) + ".ply")).string();
}

std::string DatasetLayout::contact_sheet_png() const {
    return (fs::path(root) / "contact_sheet.png").string();
}

std::string DatasetLayout::scene_dir(const std::string& split, const std::string& scene) const {
    return (split.empty() ? fs::path(root) / scene : fs::path(root) / split / scene).string();
}

std::string DatasetLayout::scene_file(const std::string& split, const std::string& scene,
                                      const char* name) const {
    return (fs::path(scene_dir(split, scene)) / name).string();
}

std::string DatasetLayout::image_path(const std::string& split, const std::string& scene,
                                      const char* folder, int im_id, const std::string& ext) const {
    return (fs::path(scene_dir(split, scene)) / folder / (bop_image_stem(im_id) + ext)).string();
}

std::string DatasetLayout::rgb_path(const std::string& split, const std::string& scene,
                                    int im_id) const {
    return image_path(split, scene, "rgb", im_id, rgb_ext);
}

std::string DatasetLayout::depth_path(const std::string& split, const std::string& scene,
                                      int im_id) const {
    return image_path(split, scene, "depth", im_id, ".png");
}

std::string DatasetLayout::nocs_path(const std::string& split, const std::string& scene,
                                     int im_id) const {
    return image_path(split, scene, "nocs", im_id, ".png");
}

std::string DatasetLayout::instance_path(const std::string& split, const std::string& scene,
                                         const char* folder, int im_id, int gt_index,
                                         const std::string& ext) const {
    return (fs::path(scene_dir(split, scene)) / folder / (bop_instance_stem(im_id, gt_index) + ext))
        .string();
}

std::string DatasetLayout::mask_path(const std::string& split, const std::string& scene,
                                     const char* folder, int im_id, int gt_index) const {
    return instance_path(split, scene, folder, im_id, gt_index, ".png");
}

std::string DatasetLayout::state_dir() const {
    return (fs::path(root) / ".ov9d").string();
}

std::string DatasetLayout::frame_record_path(const std::string& split, const std::string& scene,
                                             int im_id) const {
    return (fs::path(state_dir()) / "frames" / split / scene / (bop_image_stem(im_id) + ".json"))
        .string();
}

std::string DatasetLayout::object_record_path(int obj_id) const {
    return (fs::path(state_dir()) / "objects" / (bop_image_stem(obj_id) + ".json")).string();
}

std::string find_rgb_path(const DatasetLayout& layout, const std::string& split,
                          const std::string& scene, int im_id) {
    for (const char* ext : {".png", ".jpg", ".jpeg"}) {
        const std::string path = layout.image_path(split, scene, "rgb", im_id, ext);
        std::error_code ec;
        if (fs::is_regular_file(path, ec)) return path;
    }
    return "";
}

}  // namespace ov9d
