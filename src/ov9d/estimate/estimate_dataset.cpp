#include "ov9d/estimate/estimate_dataset.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "ov9d/core/error.h"
#include "ov9d/core/rng.h"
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

using Clock = std::chrono::steady_clock;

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

// Why an observation cannot give a pose, before any fitting; "" when it can.
std::string observation_problem(const InstanceObservation& obs, bool with_nocs) {
    if (obs.mask_pixels == 0) return "empty mask_visib (the object is not visible)";
    if (obs.depth_pixels == 0)
        return "no depth under mask_visib (" + std::to_string(obs.mask_pixels) + " pixels)";
    if (with_nocs && obs.nonfinite_nocs > 0)
        return "the NOCS holds " + std::to_string(obs.nonfinite_nocs) +
               " non-finite values under mask_visib";
    if (with_nocs && obs.points_cam_mm.empty())
        return "no NOCS under mask_visib (" + std::to_string(obs.depth_pixels) +
               " pixels with depth)";
    return "";
}

void estimate_image(const EstimateJob& job, const DatasetLayout& layout,
                    const std::map<int, std::string>& categories, const ImageTask& task,
                    std::vector<Prediction>* out) {
    const bool with_nocs = job.method == EstimateMethod::Nocs;
    const bool oracle = with_nocs && job.nocs == "gt";
    out->resize(task.instances.size());
    for (std::size_t g = 0; g < task.instances.size(); ++g) {
        Prediction& p = (*out)[g];
        p.split = task.split;
        p.scene = task.scene;
        p.im_id = task.im_id;
        p.gt_index = int(g);
        p.obj_id = task.instances[g].obj_id;
        auto c = categories.find(p.obj_id);
        if (c != categories.end()) p.category = c->second;
    }
    // The image's own files: a problem with them is every instance's status.
    std::optional<DepthImage> depth;
    std::optional<NocsImage> image_nocs;
    try {
        depth = read_depth_png(layout.depth_path(task.split, task.scene, task.im_id));
        if (oracle) image_nocs = read_dataset_nocs(layout, task.split, task.scene, task.im_id);
    } catch (const Error& e) {
        for (Prediction& p : *out) p.fit = InstanceFit::failure(e.what());
        return;
    }
    for (std::size_t g = 0; g < task.instances.size(); ++g) {
        Prediction& p = (*out)[g];
        try {
            const std::string stem = bop_instance_stem(task.im_id, int(g));
            const MaskImage mask = read_mask_png(
                layout.mask_path(task.split, task.scene, "mask_visib", task.im_id, int(g)));
            std::optional<NocsImage> predicted;
            const NocsImage* nocs = nullptr;
            if (oracle) {
                nocs = &*image_nocs;
            } else if (with_nocs) {
                const std::string file =
                    find_predicted_nocs(job.nocs, task.split, task.scene, task.im_id, int(g));
                if (file.empty()) {
                    p.fit = InstanceFit::failure("no prediction " + job.nocs + "/" + task.scene +
                                                 "/nocs/" + stem + ".{png,exr,npy}");
                    continue;
                }
                predicted = read_predicted_nocs(file);
                nocs = &*predicted;
            }
            const Clock::time_point start = Clock::now();
            InstanceObservation obs =
                observe_instance(*depth, task.camera.depth_scale, task.camera.K, mask, nocs);
            const std::string problem = observation_problem(obs, with_nocs);
            if (!problem.empty()) {
                p.fit = InstanceFit::failure(problem, int(obs.points_cam_mm.size()));
                continue;
            }
            if (with_nocs) {
                if (job.noise_sigma > 0 || job.outlier_fraction > 0) {
                    Rng rng(instance_key(job.seed, RngPurpose::Noise, task, int(g)));
                    corrupt_nocs(&obs.nocs01, job.noise_sigma, job.outlier_fraction, rng);
                }
                p.fit = fit_nocs(obs.nocs01, obs.points_cam_mm, job.ransac,
                                 instance_key(job.seed, RngPurpose::Ransac, task, int(g)));
            } else {
                p.fit = fit_pca(obs.points_cam_mm, job.pca);
            }
            p.time_s = std::chrono::duration<double>(Clock::now() - start).count();
        } catch (const Error& e) {
            p.fit = InstanceFit::failure(e.what());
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
    const Clock::time_point start = Clock::now();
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
            if (p.fit.ok)
                ++report.ok;
            else
                ++report.failures[p.fit.status];
            report.fit_s += p.time_s;
            report.file.predictions.push_back(std::move(p));
        }
    report.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    return report;
}

}  // namespace ov9d
