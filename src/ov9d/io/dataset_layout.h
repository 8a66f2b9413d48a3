// Where every file of a BOP dataset lives (docs/conventions.md, "The dataset on disk"): one set
// of path templates for the writers and every reader, as bop_toolkit's dataset_params.py has,
// so nobody formats a dataset path by hand.
#pragma once

#include <string>

namespace ov9d {

struct DatasetLayout {
    std::string root;
    std::string rgb_ext = ".jpg";  // what writers use: ".jpg" or ".png" (readers: find_rgb_path)

    // Root files.
    std::string camera_json() const;       // camera.json
    std::string class_list_json() const;   // class_list.json (OO3D-9D)
    std::string objects_json() const;      // objects.json (ov9d: obj_id → name, category, …)
    std::string models_dir() const;        // models/
    std::string models_info_json() const;  // models/models_info.json
    std::string models_info_with_symmetry_json() const;  // OO3D-9D's copy, at the root
    std::string model_path(int obj_id) const;            // models/obj_000001.ply
    std::string contact_sheet_png() const;

    // Scenes: <split>/<scene>/, or <scene>/ at the root when split is "".
    std::string scene_dir(const std::string& split, const std::string& scene) const;
    // <scene dir>/<name>: scene_camera.json, scene_gt.json, scene_gt_info.json, scene_meta.json.
    std::string scene_file(const std::string& split, const std::string& scene,
                           const char* name) const;
    // <scene dir>/<folder>/<im_id:06d><ext>: rgb, depth, nocs.
    std::string image_path(const std::string& split, const std::string& scene, const char* folder,
                           int im_id, const std::string& ext) const;
    std::string rgb_path(const std::string& split, const std::string& scene, int im_id) const;
    std::string depth_path(const std::string& split, const std::string& scene, int im_id) const;
    std::string nocs_path(const std::string& split, const std::string& scene, int im_id) const;
    // <scene dir>/<folder>/<im_id:06d>_<gt_index:06d><ext>: mask, mask_visib (.png); a
    // network's per-instance NOCS predictions use the same template.
    std::string instance_path(const std::string& split, const std::string& scene,
                              const char* folder, int im_id, int gt_index,
                              const std::string& ext = ".png") const;
    std::string mask_path(const std::string& split, const std::string& scene, const char* folder,
                          int im_id, int gt_index) const;

    // ov9d's bookkeeping, hidden from dataset readers.
    std::string state_dir() const;  // <root>/.ov9d
    std::string frame_record_path(const std::string& split, const std::string& scene,
                                  int im_id) const;
    std::string object_record_path(int obj_id) const;
};

// The RGB image of a frame as found on disk: .png, .jpg or .jpeg (BOP's datasets use all
// three), or "" when there is none.
std::string find_rgb_path(const DatasetLayout& layout, const std::string& split,
                          const std::string& scene, int im_id);

}  // namespace ov9d
