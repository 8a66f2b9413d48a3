// Exact ground truth from one primary ray through each pixel centre (no jitter, no filter):
// depth, visible instance, NOCS and normal of the visible surface, and per object the amodal
// mask with bop_toolkit's counts (px_count_all on a canvas one image size past each border).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "ov9d/core/camera.h"
#include "ov9d/render/frame_scene.h"

namespace ov9d {

struct ObjectGt {
    std::vector<std::uint8_t> amodal;   // W×H, 1 where the object alone covers the pixel centre
    std::vector<std::uint8_t> visible;  // W×H, 1 where it is the visible surface
    int px_count_all = 0;               // amodal pixels on the 3W×3H canvas
    int px_count_visib = 0;
    int px_count_valid = 0;                         // amodal pixels (in the image) with depth > 0
    std::array<int, 4> bbox_obj{-1, -1, -1, -1};    // bop_toolkit calc_2d_bbox: [x, y, w, h],
    std::array<int, 4> bbox_visib{-1, -1, -1, -1};  // w = max − min; −1s when none is visible
    double visib_fract = 0.0;
};

struct GtImages {
    int width = 0;
    int height = 0;
    std::vector<float> depth_mm;              // z along the optical axis, 0 = no surface
    std::vector<std::int32_t> gt_index;       // visible object's gt index, −1 = none
    std::vector<Eigen::Vector3f> nocs;        // visible object's NOCS, 0 where none
    std::vector<Eigen::Vector3f> normal_cam;  // unit geometric normal facing the camera
    std::vector<ObjectGt> objects;            // by gt index

    size_t pixel(int x, int y) const { return size_t(y) * width + x; }
};

// The direction (camera frame, z = 1) of the ray through continuous pixel position (px, py).
inline Vec3 camera_ray_dir(const Camera& cam, double px, double py) {
    return {(px - cam.cx()) / cam.fx(), (py - cam.cy()) / cam.fy(), 1.0};
}

// Renders every pass. `camera` gives K and the image size (its cam_from_world is not used: the
// scene is already in the camera frame). Rows run in parallel; the result does not depend on
// the thread count.
GtImages render_gt(const FrameScene& scene, const Camera& camera);

// NOCS of a model-frame point for an object whose bbox is centred at the origin.
inline Eigen::Vector3f nocs_of(const Vec3& p_model, double diagonal_mm) {
    return (p_model / diagonal_mm + Vec3::Constant(0.5)).cast<float>();
}

}  // namespace ov9d
