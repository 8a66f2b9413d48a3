// Writing a BOP dataset frame by frame, so that a killed run resumes: each frame's images are
// written atomically, then a small record of what the scene's JSON files say about it
// (`<root>/.ov9d/frames/<split>/<scene>/<im_id>.json`). A frame with a record is done. The
// scene files (scene_camera/gt/gt_info/meta.json) and the dataset's root files are assembled
// from the records, so a resumed run writes the same bytes as an uninterrupted one.
#pragma once

#include <string>
#include <vector>

#include "ov9d/core/object_info.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"

namespace ov9d {

// What the scene's JSON files hold of one image, as bop_toolkit writes it.
struct FrameRecord {
    SceneCamera camera;
    std::vector<SceneGtInstance> gt;
    std::vector<SceneGtInfo> gt_info;
    Json meta = Json::array();  // scene_meta.json's instances (OO3D-9D: min_x…size_z, symmetries)
};

// OO3D-9D's scene_meta.json entry of one instance: obj_id, name, category, the canonical bbox
// (min_x…size_z, mm) and BOP's symmetries (empty lists when none), as OV9D's loader reads it.
Json scene_meta_instance(const ObjectInfo& info);

// The images of one frame; every pointer set, masks by gt index.
struct FrameImageFiles {
    const Rgb8Image* rgb = nullptr;
    const DepthImage* depth = nullptr;
    const NocsMap* nocs = nullptr;
    std::vector<const MaskImage*> masks, masks_visib;
};

// True if the frame's record exists (its images were all written before it).
bool frame_done(const DatasetLayout& layout, const std::string& split, const std::string& scene,
                int im_id);

// Writes the images (creating folders), then the record. Throws ov9d::Error naming the file on
// any failure (a full disk), leaving whole files only and no record.
void write_frame(const DatasetLayout& layout, const std::string& split, const std::string& scene,
                 int im_id, const FrameImageFiles& images, const FrameRecord& record);

// scene_camera.json, scene_gt.json, scene_gt_info.json and scene_meta.json of every frame that
// has a record; scene_gt.json last (readers take it as the mark of a scene). Returns the frames.
int write_scene_files(const DatasetLayout& layout, const std::string& split,
                      const std::string& scene);

// An object of the dataset: its models_info entry (with symmetries) and its objects.json entry
// (name, category, mesh, symmetry class, …). Written after the model's PLY.
void write_object_record(const DatasetLayout& layout, const ObjectInfo& info,
                         const Json& objects_entry);
// The objects.json entry recorded for `obj_id`, or null when none is.
Json read_object_record(const DatasetLayout& layout, int obj_id);

// camera.json, class_list.json, and from the object records objects.json,
// models/models_info.json and models_info_with_symmetry.json.
void write_dataset_root_files(const DatasetLayout& layout, const CameraJson& camera,
                              const std::vector<std::string>& class_list);

// Removes temporaries a killed writer left (`.<name>.tmp.<pid>.<tid>…`) below `folder`.
// Returns how many. Call it before writing, never while another writer runs there.
int remove_stale_temporaries(const std::string& folder);

}  // namespace ov9d
