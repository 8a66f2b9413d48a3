#include "ov9d/core/camera.h"

namespace ov9d {

Camera ycbv_camera() {
    Camera cam;
    cam.K << 1066.778, 0.0, 312.9869, 0.0, 1067.487, 241.3109, 0.0, 0.0, 1.0;
    cam.width = 640;
    cam.height = 480;
    return cam;
}

}  // namespace ov9d
