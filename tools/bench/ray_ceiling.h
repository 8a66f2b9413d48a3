// The Embree ceiling for the GT pass: the same pixel-centre rays through the same scene, closest
// hit only, nothing done with the hit but storing its distance. Whatever the GT pass achieves
// above this is impossible; the gap is what its own work costs.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "ov9d/core/camera.h"
#include "ov9d/core/transform.h"

namespace ov9d::bench {

enum class PacketWidth { One = 1, Eight = 8, Sixteen = 16 };

// Pixels [x0, x1) × [y0, y1).
struct PixelBox {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    static PixelBox image(const Camera& cam) { return {0, 0, cam.width, cam.height}; }
    long area() const { return long(x1 - x0) * (y1 - y0); }
};

// Traces one ray per pixel centre (camera-frame origin 0, direction ((x+½−cx)/fx, (y+½−cy)/fy, 1),
// like render_gt), rows (or row blocks: 4×2 pixels for 8-wide packets, 4×4 for 16) in parallel
// on oneTBB with the coherent-rays context flag, and writes each hit's t (0 on a miss) to `t`.
// Only pixels in `box` are traced (the rest are written as misses): what a pass that skips
// pixels outside every object's projected bounding box would trace.
void trace_pixel_centres(RTCScene scene, const Camera& camera, unsigned mask, PacketWidth width,
                         const PixelBox& box, std::vector<float>* t);

// The pixels of the image the bounding box of a shape placed by cam_from_model can cover
// (1-pixel margin, as render_gt and render_rgb bound their work); the whole image if the box
// reaches behind the camera. `canvas` widens the clip to the 3W×3H amodal canvas.
PixelBox projected_box(const Vec3& bbox_min, const Vec3& bbox_max,
                       const RigidTransform& cam_from_model, const Camera& camera,
                       bool canvas = false);

}  // namespace ov9d::bench
