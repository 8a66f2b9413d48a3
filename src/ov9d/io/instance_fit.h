// What an estimator makes of one instance: a 9D pose, or the reason it could not make one.
#pragma once

#include <string>

#include "ov9d/core/pose9d.h"

namespace ov9d {

// Why an instance has no pose, one of a fixed set so that runs can be counted per reason;
// the human text (pixel counts, file names) goes into InstanceFit::detail. predictions.json
// stores the name (fit_status_name), which other tools read without ov9d's estimators.
enum class FitStatus {
    Ok,
    UnreadableImage,    // the image's depth or NOCS, or the instance's mask_visib, unreadable
    ImageSizeMismatch,  // mask_visib or the dataset's NOCS map not the depth image's size
    NoPredictionFile,   // no predicted NOCS file for the instance
    BadPrediction,      // the predicted NOCS file unreadable, misshapen or not the image's size
    EmptyMask,          // mask_visib has no pixel: the object is not visible
    NoDepth,            // no pixel of mask_visib has depth
    NonfiniteNocs,      // the NOCS is NaN or infinite somewhere under mask_visib
    NoNocs,             // the NOCS is (0, 0, 0), "none", at every pixel with depth
    TooFewPoints,       // fewer than 3 points (or correspondences) to fit
    DegeneratePoints,   // points or NOCS collinear, without extent, or not finite
    NoConsensus,        // RANSAC found no model with 3 inliers
    Other,              // a reason this version does not know (another tool's), in detail
};
constexpr int kFitStatusCount = int(FitStatus::Other) + 1;  // Other stays last

// "ok", "unreadable_image", "image_size_mismatch", "no_prediction_file", "bad_prediction",
// "empty_mask", "no_depth", "nonfinite_nocs", "no_nocs", "too_few_points", "degenerate_points",
// "no_consensus", "other".
const char* fit_status_name(FitStatus status);
// The status of a name; Other for any name not in the list above.
FitStatus fit_status_from_name(const std::string& name);

struct InstanceFit {
    FitStatus status = FitStatus::Other;
    std::string detail = "not run";  // for a failure: what went wrong, for a person to read
    Pose9D pose;                     // meaningful only when ok()
    double score = 0.0;              // in [0, 1]: the inlier fraction (NOCS), 1 (PCA)
    int points = 0;                  // correspondences or points the fit saw
    int inliers = 0;                 // of those, the ones the final fit used
    double nocs_scale_mm = 0.0;      // NOCS method: s of p_cam = s·R·(nocs − 0.5) + t, the
                                     // object's bbox diagonal as its NOCS tells it

    bool ok() const { return status == FitStatus::Ok; }

    static InstanceFit success() {
        InstanceFit f;
        f.status = FitStatus::Ok;
        f.detail.clear();
        return f;
    }
    static InstanceFit failure(FitStatus why, std::string detail, int points = 0) {
        InstanceFit f;
        f.status = why;
        f.detail = std::move(detail);
        f.points = points;
        return f;
    }
};

}  // namespace ov9d
