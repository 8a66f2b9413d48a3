// The NOCS method: NOCS ↔ camera-point correspondences give the similarity
// p_cam = s·R·(nocs − 0.5) + t, found by RANSAC; since p_model = (nocs − 0.5)·diagonal, s is the
// object's diagonal in mm and (R, t) is cam_from_model.
#pragma once

#include <cstdint>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/estimate/ransac_similarity.h"
#include "ov9d/io/instance_fit.h"

namespace ov9d {

// nocs01 and points_cam_mm correspond by index. size = 2 · max |p_model| per axis over the
// inliers' depth points in the fitted frame: the model frame is centred on its box, so one
// visible extreme per axis suffices (a partial view seldom shows both), and measured depth is
// not blurred by the NOCS's errors. So the size is as good as the view shows the extremes: an
// extreme seen edge-on is missed by up to a pixel's footprint. score = inlier fraction.
// `rng_key` seeds the sampler.
InstanceFit fit_nocs(const std::vector<Vec3>& nocs01, const std::vector<Vec3>& points_cam_mm,
                     const RansacOptions& options, std::uint64_t rng_key);

}  // namespace ov9d
