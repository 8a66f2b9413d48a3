#include "ov9d/estimate/estimate_dataset.h"

#include <cstdio>
#include <filesystem>
#include <optional>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "ov9d/core/error.h"
#include "ov9d/core/rng.h"
#include "ov9d/core/stopwatch.h"
#include "ov9d/estimate/nocs_corruption.h"
#include "ov9d/estimate/nocs_fit.h"
#include "ov9d/estimate/observation.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/nocs_source.h"
#include "ov9d/io/objects_json.h"

namespace fs = std::filesystem;

namespace ov9d {

const char* estimate_method_name(EstimateMethod m) {
    return m == EstimateMethod::Pca ? "pca" : "nocs";
}

namespace {

// One image to estimate: where it is and its instances.
struct ImageTask {
    std::string split, scene;
    int im_id = 0;
    SceneCamera camera;
    std::vector<SceneGtInstance> instances;
};

std::vector<ImageTask> list_images(const DatasetLayout& layout) {
    const auto scenes = list_scene_dirs(layout.root);
    if (scenes.empty()) throw Error(layout.root, "no scene folders (with scene_gt.json) found");
    std::vector<ImageTask> tasks;
    for (const auto& [split, scene] : scenes) {
        const SceneGt gt = read_scene_gt(layout.scene_file(split, scene, "scene_gt.json"));
        const std::string camera_path = layout.scene_file(split, scene, "scene_camera.json");
        const SceneCameras cameras = read_scene_camera(camera_path);
        for (const auto& [im_id, instances] : gt) {
            auto cam = cameras.find(im_id);
            if (cam == cameras.end())
                throw Error(camera_path,
                            "no entry for image " + std::to_string(im_id) + " of scene_gt.json");
            tasks.push_back({split, scene, im_id, cam->second, instances});
        }
    }
    return tasks;
}

std::uint64_t instance_key(std::uint64_t seed, RngPurpose purpose, const ImageTask& task,
                           int gt_index) {
    return hash_keys({seed, std::uint64_t(purpose), string_key(task.split + "/" + task.scene),
                      std::uint64_t(task.im_id), std::uint64_t(gt_index)});
}

// An instance that cannot be posed, thrown from inside its steps and caught once per instance,
// so that each step that can fail says its own reason.
struct InstanceFailure {
    InstanceFit fit;
};

// `read()`'s result, or its ov9d::Error as an InstanceFailure of reason `why`.
template <class Read>
auto read_or_fail(FitStatus why, Read&& read) {
    try {
        return read();
    } catch (const Error& e) {
        throw InstanceFailure{InstanceFit::failure(why, e.what())};
    }
}

// What the image's instances share: the depth and, for the oracle, the dataset's NOCS map.
struct ImageInputs {
    DepthImage depth;
    std::optional<NocsImage> dataset_nocs;
};

// The instance's predicted NOCS map (PRED/…/nocs/<stem>.{png,exr,npy}).
NocsImage predicted_nocs(const EstimateJob& job, const ImageTask& task, int g) {
    const std::string file = find_predicted_nocs(job.nocs, task.split, task.scene, task.im_id, g);
    if (file.empty())
        throw InstanceFailure{InstanceFit::failure(
            FitStatus::NoPredictionFile, "no prediction " + job.nocs + "/" + task.scene + "/nocs/" +
                                             bop_instance_stem(task.im_id, g) + ".{png,exr,npy}")};
    return read_or_fail(FitStatus::BadPrediction, [&] { return read_predicted_nocs(file); });
}

// The instance's pixels. Sizes that disagree are the dataset's fault for mask_visib and its own
// NOCS, the prediction's for a predicted map.
InstanceObservation observe(const ImageTask& task, const DepthImage& depth, const MaskImage& mask,
                            const NocsImage* nocs, bool predicted) {
    try {
        return observe_instance(depth, task.camera.depth_scale, task.camera.K, mask, nocs);
    } catch (const Error& e) {
        const bool mask_fits = mask.width == depth.width && mask.height == depth.height;
        throw InstanceFailure{InstanceFit::failure(
            mask_fits && predicted ? FitStatus::BadPrediction : FitStatus::ImageSizeMismatch,
            e.what())};
    }
}

// Why an observation cannot give a pose, before any fitting; nullopt when it can.
std::optional<InstanceFit> observation_problem(const InstanceObservation& obs, bool with_nocs) {
    const int points = int(obs.points_cam_mm.size());
    if (obs.mask_pixels == 0)
        return InstanceFit::failure(FitStatus::EmptyMask,
                                    "empty mask_visib (the object is not visible)", points);
    if (obs.depth_pixels == 0)
        return InstanceFit::failure(
            FitStatus::NoDepth,
            "no depth under mask_visib (" + std::to_string(obs.mask_pixels) + " pixels)", points);
    if (with_nocs && obs.nonfinite_nocs > 0)
        return InstanceFit::failure(FitStatus::NonfiniteNocs,
                                    "the NOCS holds " + std::to_string(obs.nonfinite_nocs) +
                                        " non-finite values under mask_visib",
                                    points);
    if (with_nocs && obs.points_cam_mm.empty())
        return InstanceFit::failure(
            FitStatus::NoNocs,
            "no NOCS under mask_visib (" + std::to_string(obs.depth_pixels) + " pixels with depth)",
            points);
    return std::nullopt;
}

// The instance's fit from its images; its time_s is the fitting's alone.
InstanceFit estimate_instance(const EstimateJob& job, const DatasetLayout& layout,
                              const ImageTask& task, int g, const ImageInputs& image,
                              double* time_s) {
    const bool with_nocs = job.method == EstimateMethod::Nocs;
    const MaskImage mask = read_or_fail(FitStatus::UnreadableImage, [&] {
        return read_mask_png(layout.mask_path(task.split, task.scene, "mask_visib", task.im_id, g));
    });
    std::optional<NocsImage> predicted;
    if (with_nocs && !image.dataset_nocs) predicted = predicted_nocs(job, task, g);
    const NocsImage* nocs = predicted            ? &*predicted
                            : image.dataset_nocs ? &*image.dataset_nocs
                                                 : nullptr;
    const auto start = SteadyClock::now();
    InstanceObservation obs = observe(task, image.depth, mask, nocs, predicted.has_value());
    if (std::optional<InstanceFit> problem = observation_problem(obs, with_nocs)) return *problem;
    InstanceFit fit;
    if (with_nocs) {
        if (job.noise_sigma > 0 || job.outlier_fraction > 0) {
            Rng rng(instance_key(job.seed, RngPurpose::Noise, task, g));
            corrupt_nocs(&obs.nocs01, job.noise_sigma, job.outlier_fraction, rng);
        }
        fit = fit_nocs(obs.nocs01, obs.points_cam_mm, job.ransac,
                       instance_key(job.seed, RngPurpose::Ransac, task, g));
    } else {
        fit = fit_pca(obs.points_cam_mm, job.pca);
    }
    *time_s = seconds_since(start);
    return fit;
}

// The image's predictions, each one's instance named and its category given, not yet fitted.
std::vector<Prediction> image_predictions(const ImageTask& task,
                                          const std::map<int, std::string>& categories) {
    std::vector<Prediction> out(task.instances.size());
    for (std::size_t g = 0; g < task.instances.size(); ++g) {
        Prediction& p = out[g];
        p.split = task.split;
        p.scene = task.scene;
        p.im_id = task.im_id;
        p.gt_index = int(g);
        p.obj_id = task.instances[g].obj_id;
        auto c = categories.find(p.obj_id);
        if (c != categories.end()) p.category = c->second;
    }
    return out;
}

void estimate_image(const EstimateJob& job, const DatasetLayout& layout,
                    const std::map<int, std::string>& categories, const ImageTask& task,
                    std::vector<Prediction>* out) {
    *out = image_predictions(task, categories);
    // The image's own files: a problem with them is every instance's status.
    ImageInputs image;
    try {
        image.depth = read_depth_png(layout.depth_path(task.split, task.scene, task.im_id));
        if (job.method == EstimateMethod::Nocs && job.nocs == "gt")
            image.dataset_nocs = read_dataset_nocs(layout, task.split, task.scene, task.im_id);
    } catch (const Error& e) {
        for (Prediction& p : *out)
            p.fit = InstanceFit::failure(FitStatus::UnreadableImage, e.what());
        return;
    }
    for (Prediction& p : *out) {
        try {
            p.fit = estimate_instance(job, layout, task, p.gt_index, image, &p.time_s);
        } catch (const InstanceFailure& failure) {
            p.fit = failure.fit;
        } catch (const Error& e) {
            // Every step above names its own reason; this keeps the promise that one
            // instance's problem never stops the run, should a step throw unannounced.
            p.fit = InstanceFit::failure(FitStatus::Other, e.what());
        }
    }
}

Json job_options(const EstimateJob& job) {
    Json o = Json::object();
    o["seed"] = job.seed;
    if (job.method == EstimateMethod::Pca) {
        o["percentile"] = job.pca.percentile;
        return o;
    }
    o["nocs"] = job.nocs;
    o["noise"] = job.noise_sigma;
    o["outliers"] = job.outlier_fraction;
    o["inlier_threshold"] = job.ransac.inlier_threshold;
    o["confidence"] = job.ransac.confidence;
    o["max_iterations"] = job.ransac.max_iterations;
    return o;
}

}  // namespace

EstimateReport estimate_dataset(const EstimateJob& job) {
    const auto start = SteadyClock::now();
    if (job.method == EstimateMethod::Nocs && job.nocs != "gt") {
        std::error_code ec;
        if (!fs::is_directory(job.nocs, ec))
            throw Error(job.nocs, "the NOCS predictions folder does not exist");
    }
    DatasetLayout layout;
    layout.root = job.dataset;
    const std::map<int, std::string> categories = read_object_categories(job.dataset);
    const std::vector<ImageTask> tasks = list_images(layout);
    if (job.on_start) job.on_start(tasks.size());

    std::optional<tbb::global_control> threads;
    if (job.threads > 0)
        threads.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(job.threads));
    std::vector<std::vector<Prediction>> per_image(tasks.size());
    tbb::parallel_for(std::size_t(0), tasks.size(), [&](std::size_t i) {
        estimate_image(job, layout, categories, tasks[i], &per_image[i]);
        if (job.on_image) job.on_image();
    });

    EstimateReport report;
    report.file.method = estimate_method_name(job.method);
    report.file.options = job_options(job);
    for (std::vector<Prediction>& image : per_image)
        for (Prediction& p : image) {
            ++report.instances;
            if (p.fit.ok()) {
                ++report.ok;
            } else {
                ++report.failures[p.fit.status];
                report.first_failure_detail.emplace(p.fit.status, p.fit.detail);
            }
            report.fit_s += p.time_s;
            report.file.predictions.push_back(std::move(p));
        }
    report.wall_s = seconds_since(start);
    return report;
}

}  // namespace ov9d
