// BOP's per-dataset and per-scene JSON files, typed. Unknown keys are kept (`extra`) and written
// back, so reading and writing a bop_toolkit file gives the same bytes.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ov9d/core/camera.h"
#include "ov9d/core/object_info.h"
#include "ov9d/core/transform.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

// camera.json: {"cx", "cy", "depth_scale", "fx", "fy", "height", "width"}.
struct CameraJson {
    double fx = 0, fy = 0, cx = 0, cy = 0;
    int width = 0, height = 0;
    double depth_scale = 1.0;
    Json extra = Json::object();
};

// camera.json of a dataset whose images `camera` takes (its K and size).
CameraJson camera_json_of(const Camera& camera, double depth_scale);

// One image of scene_camera.json.
struct SceneCamera {
    Mat3 K = Mat3::Identity();                     // cam_K
    double depth_scale = 1.0;                      // depth_scale
    std::optional<RigidTransform> cam_from_world;  // cam_R_w2c, cam_t_w2c (mm)
    Json extra = Json::object();                   // e.g. elev, mode
};

// One instance of scene_gt.json.
struct SceneGtInstance {
    int obj_id = 0;
    RigidTransform cam_from_model;  // cam_R_m2c, cam_t_m2c (mm)
    Json extra = Json::object();
};

// One instance of scene_gt_info.json (bop_toolkit's calc_gt_info definitions).
struct SceneGtInfo {
    std::array<int, 4> bbox_obj{-1, -1, -1, -1};  // [x, y, w, h] of the amodal mask
    std::array<int, 4> bbox_visib{-1, -1, -1, -1};
    int px_count_all = 0;
    int px_count_valid = 0;
    int px_count_visib = 0;
    double visib_fract = 0.0;
    Json extra = Json::object();
};

using SceneCameras = std::map<int, SceneCamera>;               // im_id →
using SceneGt = std::map<int, std::vector<SceneGtInstance>>;   // im_id → gt index →
using SceneGtInfos = std::map<int, std::vector<SceneGtInfo>>;  // im_id → gt index →
using ModelsInfo = std::map<int, ObjectInfo>;                  // obj_id →

// The read_* functions validate types, lengths and ranges (rotations must be rotations, within
// 1e-3) and throw ov9d::Error naming the file and the entry. Integer fields must be JSON
// integers; float fields accept integers too (written back as floats, "1" → "1.0", the way
// bop_toolkit's numpy values print). The parse_* functions do the same on parsed JSON;
// `source` names it in messages.
CameraJson read_camera_json(const std::string& path);
void write_camera_json(const std::string& path, const CameraJson& camera);

SceneCameras read_scene_camera(const std::string& path);
void write_scene_camera(const std::string& path, const SceneCameras& cameras);

SceneGt read_scene_gt(const std::string& path);
void write_scene_gt(const std::string& path, const SceneGt& gt);

SceneGtInfos read_scene_gt_info(const std::string& path);
void write_scene_gt_info(const std::string& path, const SceneGtInfos& info);

// models_info.json: diameter, min_x…, size_x…, symmetries_discrete, symmetries_continuous.
// Only those keys are kept (name and category live in objects.json). Symmetry numbers that are
// whole are written as integers ("axis": [0, 0, 1]), as BOP's own files have them; the others
// as floats. So "1.0" in a symmetry is written back as "1", and an empty symmetries list is
// not written back at all.
ModelsInfo read_models_info(const std::string& path);
void write_models_info(const std::string& path, const ModelsInfo& info);

CameraJson parse_camera_json(const Json& json, const std::string& source);
SceneCameras parse_scene_camera(const Json& json, const std::string& source);
SceneGt parse_scene_gt(const Json& json, const std::string& source);
SceneGtInfos parse_scene_gt_info(const Json& json, const std::string& source);
ModelsInfo parse_models_info(const Json& json, const std::string& source);

// The typed value ↔ bop_toolkit JSON, for callers that embed them (scene_meta.json, tests).
// `context` names the entry in messages ("im 3, gt 1").
Json to_json(const CameraJson& c);
Json to_json(const SceneCamera& c);
Json to_json(const SceneGtInstance& g);
Json to_json(const SceneGtInfo& g);
Json models_info_entry_to_json(const ObjectInfo& info);
SceneCamera scene_camera_from_json(const Json& json, const std::string& source,
                                   const std::string& context);
SceneGtInstance scene_gt_instance_from_json(const Json& json, const std::string& source,
                                            const std::string& context);
SceneGtInfo scene_gt_info_from_json(const Json& json, const std::string& source,
                                    const std::string& context);
// obj_id is left 0: in models_info.json it is the key.
ObjectInfo models_info_entry_from_json(const Json& json, const std::string& source,
                                       const std::string& context);

// BOP's `symmetries_discrete` and `symmetries_continuous` keys of the object `reader` reads
// (either may be absent), validated as in models_info.json, into info's symmetry lists; and
// back, with the same number formatting. Shared by models_info.json and the symmetry
// annotation files.
void read_symmetries(JsonReader& reader, ObjectInfo* info);
void symmetries_to_json(const ObjectInfo& info, Json* object);

// Whole files, as write_* writes them.
Json to_json(const SceneCameras& cameras);
Json to_json(const SceneGt& gt);
Json to_json(const SceneGtInfos& info);
Json to_json(const ModelsInfo& info);

}  // namespace ov9d
