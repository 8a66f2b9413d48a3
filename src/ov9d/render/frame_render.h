// One frame, whole: the exact ground-truth passes and the path-traced RGB of the same scene,
// converted to what a dataset frame stores. A thin composition of render_gt and render_rgb.
#pragma once

#include <cstdint>
#include <vector>

#include "ov9d/core/camera.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/environment.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/lights.h"
#include "ov9d/render/path_tracer.h"

namespace ov9d {

// What a frame holds, in the camera frame (mm). The shapes the instances point to, and the
// environment, must outlive the call.
struct FrameSetup {
    std::vector<RenderInstance> instances;  // objects (gt index = order) and scenery
    std::vector<RectLight> rect_lights;
    std::vector<PointLight> point_lights;
    const Environment* environment = nullptr;  // required; lights the scene and, by default, is
                                               // the background
    Background background;
};

// Wall-clock seconds of each stage.
struct FrameTimings {
    double scene_s = 0;  // instancing the BVHs and lights into one Embree scene
    double gt_s = 0;     // depth, masks, NOCS, counts
    double rgb_s = 0;    // path tracing
};

// One annotated object of the frame, as BOP stores it.
struct ObjectImages {
    MaskImage mask;        // amodal: 1 where the object alone covers the pixel centre
    MaskImage mask_visib;  // 1 where it is the visible surface
    SceneGtInfo gt_info;   // bop_toolkit's counts and boxes
};

struct FrameImages {
    int width = 0;
    int height = 0;
    RgbImage rgb_linear;                // the path tracer's linear radiance
    Rgb8Image rgb8;                     // its 8-bit sRGB encoding, what rgb/ stores
    std::vector<float> depth_mm;        // z along the optical axis, 0 = no surface
    NocsMap nocs;                       // visible object's NOCS
    std::vector<ObjectImages> objects;  // by gt index
    FrameTimings timings;
    // RGB samples that were not finite and counted as black (rgb_linear.dropped_samples, which
    // also has the first such pixel): 0 in a healthy render; a dataset should report the rest.
    std::int64_t dropped_samples = 0;
};

// Renders the ground truth and the RGB of `setup` seen by `camera` (K and size; the scene is
// already in the camera frame). Deterministic for given settings, whatever the thread count.
// Throws ov9d::Error on bad settings or a setup without an environment.
FrameImages render_frame(const EmbreeDevice& device, const FrameSetup& setup, const Camera& camera,
                         const RenderSettings& settings);

// scene_gt_info.json's entry of one object of render_gt's output.
SceneGtInfo scene_gt_info_of(const ObjectGt& object);

}  // namespace ov9d
