// The NOCS a pixel must hold, from the depth behind it: back-project the depth at the pixel's
// centre (u + 0.5, v + 0.5), move the point into the model frame, normalise by the bbox.
#pragma once

#include <vector>

#include "ov9d/core/camera.h"
#include "ov9d/core/object_info.h"
#include "ov9d/core/transform.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/nocs_image.h"

namespace ov9d {

// NOCS of a model-frame point: (p − bbox centre) / ‖size‖ + 0.5. For ov9d's models the bbox
// centre is the origin; other datasets' models need not be centred.
Vec3 nocs_of_model_point(const Vec3& p_model, const ObjectInfo& model);

// How far a stored NOCS may be from the back-projected one (Euclidean, NOCS units): 1/1000 of
// the diagonal, plus half a depth step (depth_scale / 2 mm along z, |p| / z times that along the
// ray), plus the 16-bit PNG's rounding.
double nocs_tolerance(const Vec3& p_cam, double depth_scale, const ObjectInfo& model);

struct NocsPixelError {
    int x = 0, y = 0;
    double error = 0, tolerance = 0;
};

struct NocsComparison {
    long long compared = 0;             // pixels of the mask with depth > 0
    long long bad = 0;                  // of those, beyond the tolerance
    std::vector<NocsPixelError> worst;  // the worst bad pixels, worst first (a few)
};

// Compares every pixel of `mask_visib` with depth > 0. Images must have the same size.
NocsComparison compare_nocs_with_depth(const NocsPngImage& nocs, const DepthImage& depth,
                                       const MaskImage& mask_visib, const Mat3& K,
                                       double depth_scale, const RigidTransform& cam_from_model,
                                       const ObjectInfo& model, int keep_worst = 3);

}  // namespace ov9d
