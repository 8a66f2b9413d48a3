// A category-level 9D pose: rotation and translation (cam_from_model) and the 3D size.
#pragma once

#include "ov9d/core/transform.h"

namespace ov9d {

struct Pose9D {
    Mat3 R = Mat3::Identity();  // cam_from_model rotation
    Vec3 t = Vec3::Zero();      // cam_from_model translation, mm (the bbox centre in camera frame)
    Vec3 size = Vec3::Zero();   // bounding-box extents along the model axes, mm

    RigidTransform cam_from_model() const { return {R, t}; }
};

}  // namespace ov9d
