// Pose estimation over a whole dataset: every annotated instance (scene_gt.json) of every
// scene, seen through its visible mask and depth (the paper's protocol: ground-truth masks),
// by the PCA baseline or the NOCS method with the dataset's own NOCS (oracle) or predictions.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "ov9d/estimate/pca_fit.h"
#include "ov9d/estimate/ransac_similarity.h"
#include "ov9d/io/predictions.h"

namespace ov9d {

enum class EstimateMethod { Pca, Nocs };
const char* estimate_method_name(EstimateMethod m);  // "pca", "nocs"

struct EstimateJob {
    std::string dataset;
    EstimateMethod method = EstimateMethod::Nocs;
    // NOCS method: "gt" (the dataset's nocs/ maps) or a predictions folder
    // PRED/[<split>/]<scene>/nocs/<im_id>_<gt_index>.{png,exr,npy}.
    std::string nocs = "gt";
    double noise_sigma = 0.0;       // Gaussian noise added to the NOCS, NOCS units
    double outlier_fraction = 0.0;  // fraction of correspondences replaced by uniform NOCS
    PcaOptions pca;
    RansacOptions ransac;
    std::uint64_t seed = 0;
    int threads = 0;  // 0: all cores
    // Progress: called once with the number of images, then once per image done (any thread).
    std::function<void(std::size_t images)> on_start;
    std::function<void()> on_image;
};

struct EstimateReport {
    PredictionsFile file;  // predictions in (split, scene, im_id, gt_index) order
    int instances = 0;
    int ok = 0;
    std::map<FitStatus, int> failures;                      // reason → instances
    std::map<FitStatus, std::string> first_failure_detail;  // reason → its first instance's text
    double wall_s = 0;
    double fit_s = 0;  // summed time_s
};

// Throws ov9d::Error when the dataset cannot be read as one (no scenes, a broken
// scene_gt.json or scene_camera.json, a predictions folder that does not exist). A problem
// with one image or instance (a missing depth or mask, a prediction of the wrong size, too few
// points) becomes that instance's status (a FitStatus and its detail) instead.
EstimateReport estimate_dataset(const EstimateJob& job);

}  // namespace ov9d
