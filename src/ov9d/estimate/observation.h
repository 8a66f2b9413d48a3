// What one annotated instance shows an estimator: the pixels of its visible mask that have
// depth, back-projected to camera-frame points, and the NOCS predicted at each of them.
#pragma once

#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/nocs_image.h"

namespace ov9d {

struct InstanceObservation {
    std::vector<Vec3> points_cam_mm;  // pixel centres (u + 0.5, v + 0.5) at their depth
    std::vector<Vec3> nocs01;         // NOCS at the same pixels; empty when no map was given
    int mask_pixels = 0;              // pixels set in mask_visib
    int depth_pixels = 0;             // of those, with depth (> 0)
    int missing_nocs = 0;             // with depth, but NOCS (0, 0, 0)
    int nonfinite_nocs = 0;           // with depth, but a NaN or infinite NOCS
};

// Throws ov9d::Error (file "") when the mask or the NOCS map is not the depth image's size.
// With a NOCS map, only pixels with depth and a finite, non-zero NOCS become points.
InstanceObservation observe_instance(const DepthImage& depth, double depth_scale, const Mat3& K,
                                     const MaskImage& mask_visib, const NocsImage* nocs);

}  // namespace ov9d
