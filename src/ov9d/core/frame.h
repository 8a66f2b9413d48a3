// One rendered (or captured) image: the camera and the object instances it sees.
#pragma once

#include <vector>

#include "ov9d/core/camera.h"

namespace ov9d {

struct Instance {
    int obj_id = 0;
    RigidTransform cam_from_model;  // BOP cam_R_m2c, cam_t_m2c (mm)
};

struct Frame {
    int scene_id = 0;
    int im_id = 0;
    Camera camera;
    std::vector<Instance> instances;  // BOP gt index = position here
};

}  // namespace ov9d
