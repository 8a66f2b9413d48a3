// The frame of cycles_frame.py rebuilt for ov9d: Blender's z-up world, the mesh where Blender's
// importer puts it, a camera at 4× the bounding-box diagonal looking at the box centre, a square
// area light of side diag at 3·diag above the centre facing down, and a constant grey world.
// Everything is handed to ov9d in the camera frame (OpenCV: x right, y down, z forward), mm.
#pragma once

#include <string>

#include "ov9d/core/camera.h"
#include "ov9d/core/transform.h"
#include "ov9d/mesh/model.h"
#include "ov9d/render/color.h"
#include "ov9d/render/frame_scene.h"

namespace ov9d::bench {

// A mesh file in the model frame (mm, origin at the bbox centre).
Model load_model(const std::string& path, double scale_to_mm);

// Where Blender 3.4's importer puts a file's model frame in its z-up world: OBJ files are read
// as y-up (forward −z) and turned up by +90° about x; PLY and the rest are taken as they are.
Mat3 blender_world_from_model(const std::string& path);

// An OpenCV camera at `eye` looking at `target`, its image "up" (−y) as close to `up` as
// possible — what Blender's to_track_quat("-Z", "Y") does for its own camera.
RigidTransform look_at_cam_from_world(const Vec3& eye, const Vec3& target, const Vec3& up);

struct CyclesFrame {
    RigidTransform cam_from_world;
    RigidTransform cam_from_model;
    double diag_mm = 0;
    RectLight light;     // camera frame
    Rgb world_radiance;  // constant environment
};

// The placement, light and world of cycles_frame.py for a model whose bbox centre is the model
// origin (canonical models are). `bbox_size_mm` is the box's extents.
CyclesFrame cycles_frame(const Mat3& world_from_model, const Vec3& bbox_size_mm);

// Blender's camera for cycles_frame.py: square pixels, fx = YCB-V's, principal point at the
// image centre (Blender has no off-centre principal point unless shifted).
Camera blender_camera();

}  // namespace ov9d::bench
