// What the checks of one dataset share: its files read leniently (a broken entry becomes a
// finding and an empty optional, the rest stays usable), and the list findings go to. Internal
// to src/ov9d/check/.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ov9d/check/dataset_check.h"
#include "ov9d/check/finding.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset_layout.h"

namespace ov9d::check_detail {

// Findings of one scene (or of the dataset's own files, scene "").
class FindingList {
  public:
    explicit FindingList(std::string scene = "") : scene_(std::move(scene)) {}

    void add(Severity severity, std::string check, std::string file, int im_id, int gt_index,
             std::string message);
    void error(std::string check, std::string file, int im_id, int gt_index, std::string message) {
        add(Severity::Error, std::move(check), std::move(file), im_id, gt_index,
            std::move(message));
    }
    void warning(std::string check, std::string file, int im_id, int gt_index,
                 std::string message) {
        add(Severity::Warning, std::move(check), std::move(file), im_id, gt_index,
            std::move(message));
    }
    void info(std::string check, std::string file, std::string message) {
        add(Severity::Info, std::move(check), std::move(file), -1, -1, std::move(message));
    }

    std::vector<Finding>& items() { return items_; }

  private:
    std::string scene_;
    std::vector<Finding> items_;
};

// One image's instances in scene_gt.json / scene_gt_info.json: nullopt where the entry is broken.
using GtEntries = std::vector<std::optional<SceneGtInstance>>;
using GtInfoEntries = std::vector<std::optional<SceneGtInfo>>;

struct SceneData {
    DatasetLayout layout;      // the dataset's
    std::string split, name;   // split "" when the scene sits at the root
    std::string key;           // "<split>/<scene>" or "<scene>"
    std::string path;          // the scene's folder
    std::string color_folder;  // "rgb", "gray", or "" when the scene has neither
    bool has_depth = false, has_mask = false, has_mask_visib = false, has_nocs = false;

    bool has_cameras = false;  // scene_camera.json was read (some entries may be broken)
    std::map<int, std::optional<SceneCamera>> cameras;
    bool has_gt = false;
    std::map<int, std::optional<GtEntries>> gt;  // nullopt: the image's entry is not a list
    bool has_gt_info = false;
    std::map<int, std::optional<GtInfoEntries>> gt_info;

    std::vector<int> im_ids;  // images to check: those of scene_gt.json and scene_camera.json

    std::string file(const std::string& rel) const { return path + "/" + rel; }
};

struct DatasetData {
    std::string root;
    DatasetLayout layout;
    std::optional<CameraJson> camera;  // camera.json, when present and valid
    bool has_models_info = false;
    ModelsInfo models_info;  // the entries that parsed
    std::string models_info_path;
    CheckOptions options;
};

// What the image checks counted, for the report.
struct ImageStats {
    int instances = 0;
    long long nocs_pixels = 0;
};

// (split, scene) pairs below root, as scan_dataset finds them, but without reading any file:
// a broken scene_gt.json is a finding here, not a reason to stop.
std::vector<std::pair<std::string, std::string>> find_scene_dirs(const std::string& root);

// camera.json and models/models_info.json.
DatasetData read_dataset_files(const std::string& root, const CheckOptions& options,
                               FindingList* findings);

// The scene's JSON files, per entry; folder presence; which images there are; cross-file ids.
SceneData read_scene(const std::string& root, const std::string& split, const std::string& name,
                     const DatasetData& dataset, FindingList* findings);

// Every file of one image and every instance in it.
void check_image(const DatasetData& dataset, const SceneData& scene, int im_id,
                 FindingList* findings, ImageStats* stats);

// Every obj_id of a scene_gt.json has a models_info.json entry (when there is the file).
void check_used_objects(const DatasetData& dataset, const std::map<int, std::string>& used,
                        FindingList* findings);

// models/obj_XXXXXX.ply against models_info.json. `used` maps each obj_id of any scene_gt.json
// to the file that first uses it.
void check_models(const DatasetData& dataset, const std::map<int, std::string>& used,
                  FindingList* findings, int* models_checked);

}  // namespace ov9d::check_detail
