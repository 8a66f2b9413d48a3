// What an estimator makes of one instance: a 9D pose, or the reason it could not make one.
#pragma once

#include <string>

#include "ov9d/core/pose9d.h"

namespace ov9d {

struct InstanceFit {
    bool ok = false;
    std::string status = "not run";  // "ok", or why there is no pose
    Pose9D pose;                     // meaningful only when ok
    double score = 0.0;              // in [0, 1]: the inlier fraction (NOCS), 1 (PCA)
    int points = 0;                  // correspondences or points the fit saw
    int inliers = 0;                 // of those, the ones the final fit used
    double nocs_scale_mm = 0.0;      // NOCS method: s of p_cam = s·R·(nocs − 0.5) + t, the
                                     // object's bbox diagonal as its NOCS tells it

    static InstanceFit failure(std::string why, int points = 0) {
        InstanceFit f;
        f.status = std::move(why);
        f.points = points;
        return f;
    }
};

}  // namespace ov9d
