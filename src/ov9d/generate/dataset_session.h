// A dataset being generated: one output folder claimed for one command and the settings that
// make its bytes, objects registered once, frames written resumably, and the scene and root
// files assembled from what is recorded. Every generator (`render single`, `render frame`, the
// coming `render multi`) goes through it, so all keep the same rules:
// - Claim: a folder that does not exist, is empty, or was claimed with the same identity is
//   ours (the run resumes); one claimed with another identity is refused naming what differs
//   (with `force`, its frame and object records are dropped so everything renders again); any
//   other non-empty folder is refused unless `force`.
// - Crash safety (io/dataset_writer.h): a frame's images are written atomically, then its record;
//   a frame with a record is done; scene files and root files are rebuilt from records only, so
//   a killed run, run again, gives the bytes of an uninterrupted one.
#pragma once

#include <string>
#include <vector>

#include "ov9d/core/camera.h"
#include "ov9d/core/object_info.h"
#include "ov9d/io/dataset_writer.h"
#include "ov9d/mesh/model.h"
#include "ov9d/render/frame_render.h"

namespace ov9d {

// One image of the dataset.
struct FrameId {
    std::string split, scene;
    int im_id = 0;
};

// One annotated object of a frame, in the order of FrameImages::objects (its gt index).
struct FrameInstance {
    const ObjectInfo* info = nullptr;  // obj_id, name, category, bbox, symmetries
    RigidTransform cam_from_model;
};

// A row of contact_sheet.png: the first frames of an object (or a scene) that are done.
struct ContactSheetSource {
    std::string label;
    std::vector<FrameId> frames;
};

class DatasetSession {
  public:
    // Claims `layout.root` for `identity` ({"command": "render single", …}); see above.
    // Throws ov9d::Error naming the folder when it is refused.
    DatasetSession(DatasetLayout layout, Json identity, bool force);
    // The same refusals without writing anything, for a generator that renders before it
    // writes (so bad input leaves no folder behind).
    static void check(const DatasetLayout& layout, const Json& identity, bool force);

    const DatasetLayout& layout() const { return layout_; }

    // The objects.json entry a run recorded for obj_id, or null.
    Json recorded_object(int obj_id) const;
    // Writes the model's BOP PLY, then its record (models_info entry and `objects_entry`). When
    // an earlier run recorded another entry for its obj_id, refuses (naming both) unless
    // forced; forced, the frames of `scenes` (which show the old object) are dropped.
    void register_object(const Model& model, const Json& objects_entry, const std::string& split,
                         const std::vector<std::string>& scenes);

    bool frame_done(const FrameId& frame) const;
    // Writes one rendered frame: RGB, depth (16-bit PNG at the frame's depth_scale: `depth_scale`,
    // or the next of 0.1, 0.2, 0.5, 1, 2, 5, … that holds its farthest depth), NOCS and each
    // instance's masks, atomically, then its record (camera with that depth_scale, poses,
    // counts, scene_meta). A frame done before is forgotten first, so a crash while rewriting it
    // leaves it not done. Returns the depth_scale used.
    double write_frame(const FrameId& frame, const FrameImages& images, const Camera& camera,
                       double depth_scale, const std::vector<FrameInstance>& instances) const;

    // scene_camera/gt/gt_info/meta.json of a scene, from the records of its frames.
    void write_scene(const std::string& split, const std::string& scene) const;
    bool scene_written(const std::string& split, const std::string& scene) const;

    // camera.json, class_list.json, objects.json, models_info (from the object records).
    void write_root_files(const CameraJson& camera,
                          const std::vector<std::string>& class_list) const;
    // contact_sheet.png from the frames of each row that are done, up to `per_row`, read back
    // from disk (so a resumed run draws the same sheet). Returns its path, "" when nothing shows.
    std::string write_contact_sheet(const std::vector<ContactSheetSource>& rows, int per_row) const;

  private:
    DatasetLayout layout_;
    bool force_;
};

// The files write_frame stores of `images`: its RGB and NOCS, `depth` (depth_mm as BOP's PNG
// values), and every object's masks by gt index. Points into both; they must outlive the result.
FrameImageFiles frame_image_files(const FrameImages& images, const DepthImage& depth);

}  // namespace ov9d
