#include "ov9d/eval/visualize.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "ov9d/core/error.h"
#include "ov9d/eval/pose_overlay.h"
#include "ov9d/eval/symmetry_model.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/contact_sheet.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/image_file.h"
#include "ov9d/io/nocs_source.h"
#include "ov9d/io/predictions.h"
#include "ov9d/io/preview.h"

namespace fs = std::filesystem;

namespace ov9d {
namespace {

// What every picture of a run reads besides its own image.
struct VisContext {
    const VisJob& job;
    DatasetLayout dataset;
    ModelsInfo models;
    std::optional<PredictionIndex> predictions;
    bool with_pred = false;
};

// Copies a network's NOCS prediction for one instance into *pred_nocs under its visible mask.
void add_predicted_nocs(const VisContext& c, const std::string& split, const std::string& scene,
                        int im, int g, const MaskImage& mask, NocsImage* pred_nocs) {
    const std::string file = find_predicted_nocs(c.job.pred_nocs, split, scene, im, g);
    if (file.empty()) return;
    const NocsImage n = read_predicted_nocs(file);
    if (n.width != pred_nocs->width || n.height != pred_nocs->height) return;
    for (int v = 0; v < n.height; ++v)
        for (int u = 0; u < n.width; ++u)
            if (mask.at(u, v))
                for (int k = 0; k < 3; ++k) pred_nocs->at(u, v, k) = n.at(u, v, k);
}

// The panels of one image: boxes over the RGB, the true NOCS and (with predictions) the
// predicted NOCS, with their labels.
std::pair<std::vector<Rgb8Image>, std::vector<std::string>> image_panels(
    const VisContext& c, const std::string& split, const std::string& scene, int im,
    const SceneCamera& camera, const std::vector<SceneGtInstance>& instances) {
    const std::string rgb = find_rgb_path(c.dataset, split, scene, im);
    if (rgb.empty())
        throw Error(c.dataset.image_path(split, scene, "rgb", im, ".png"),
                    "no RGB image for image " + std::to_string(im));
    Rgb8Image overlay = read_rgb_image(rgb);
    const DepthImage depth = read_depth_png(c.dataset.depth_path(split, scene, im));
    const NocsImage gt_nocs = read_dataset_nocs(c.dataset, split, scene, im);
    NocsImage pred_nocs{gt_nocs.width, gt_nocs.height, 3,
                        std::vector<float>(gt_nocs.pixels.size(), 0.0f)};
    std::vector<OverlayBox> boxes;
    for (std::size_t g = 0; g < instances.size(); ++g) {
        const ObjectInfo& info = c.models.at(instances[g].obj_id);
        boxes.push_back({box_pose(info, instances[g].cam_from_model), {0.1f, 0.9f, 0.1f}});
        const Prediction* p =
            c.predictions ? c.predictions->find(split, scene, im, int(g)) : nullptr;
        const bool posed = p && p->fit.ok();
        if (posed) boxes.push_back({p->fit.pose, {0.2f, 0.4f, 1.0f}});
        if (!c.with_pred) continue;
        const MaskImage mask =
            read_mask_png(c.dataset.mask_path(split, scene, "mask_visib", im, int(g)));
        if (!c.job.pred_nocs.empty())
            add_predicted_nocs(c, split, scene, im, int(g), mask, &pred_nocs);
        else if (posed)
            add_pose_nocs(depth, camera.depth_scale, camera.K, mask, p->fit.pose, &pred_nocs);
    }
    draw_boxes(&overlay, camera.K, boxes);
    std::vector<Rgb8Image> panels = {overlay, nocs_to_rgb8(gt_nocs)};
    std::vector<std::string> labels = {
        c.with_pred ? "boxes: truth green, prediction blue" : "boxes: truth", "NOCS (truth)"};
    if (c.with_pred) {
        panels.push_back(nocs_to_rgb8(pred_nocs));
        labels.push_back(c.job.pred_nocs.empty() ? "NOCS of the predicted pose"
                                                 : "NOCS (prediction)");
    }
    return {panels, labels};
}

// The chosen images of a scene: --im-ids (each must exist), or its first max_images.
std::vector<int> chosen_images(const VisJob& job, const SceneGt& gt, const std::string& gt_path) {
    std::vector<int> ims;
    if (!job.im_ids.empty()) {
        for (int im : job.im_ids)
            if (!gt.count(im)) throw Error(gt_path, "no image " + std::to_string(im));
        return job.im_ids;
    }
    for (const auto& [im, instances] : gt)
        if (int(ims.size()) < job.max_images) ims.push_back(im);
    return ims;
}

void visualize_scene(const VisContext& c, const std::string& split, const std::string& scene,
                     VisReport* report) {
    const std::string gt_path = c.dataset.scene_file(split, scene, "scene_gt.json");
    const SceneGt gt = read_scene_gt(gt_path);
    const SceneCameras cameras =
        read_scene_camera(c.dataset.scene_file(split, scene, "scene_camera.json"));
    DatasetLayout out;
    out.root = c.job.out;
    const std::string out_dir = out.scene_dir(split, scene);
    make_folders(out_dir);
    std::vector<ContactSheetRow> rows;
    for (int im : chosen_images(c.job, gt, gt_path)) {
        const auto [panels, labels] = image_panels(c, split, scene, im, cameras.at(im), gt.at(im));
        const std::string file = (fs::path(out_dir) / (bop_image_stem(im) + ".png")).string();
        write_image_file(file, labelled_panels(panels, labels), "png", "", "vis PNG");
        report->files.push_back(file);
        ++report->images;
        rows.push_back({"im " + std::to_string(im), panels});
    }
    if (!rows.empty()) {
        const std::string sheet = (fs::path(out_dir) / "contact_sheet.png").string();
        write_contact_sheet_png(sheet, rows, 160);
        report->contact_sheets.push_back(sheet);
    }
}

}  // namespace

VisReport visualize_dataset(const VisJob& job) {
    VisContext c{job, {}, {}, {}, false};
    c.dataset.root = job.dataset;
    c.models = read_models_info(c.dataset.models_info_json());
    const auto scenes = list_scene_dirs(job.dataset);
    PredictionsFile predictions;
    if (!job.predictions.empty()) {
        predictions = read_predictions_json(job.predictions);
        c.predictions.emplace(predictions.predictions, scenes, job.predictions);
    }
    c.with_pred = !job.predictions.empty() || !job.pred_nocs.empty();

    std::set<std::string> wanted(job.scenes.begin(), job.scenes.end());
    for (const std::string& s : wanted)
        if (std::none_of(scenes.begin(), scenes.end(),
                         [&](const auto& p) { return p.second == s; }))
            throw Error(job.dataset, "no scene '" + s + "'");
    VisReport report;
    for (const auto& [split, scene] : scenes)
        if (wanted.empty() || wanted.count(scene)) visualize_scene(c, split, scene, &report);
    return report;
}

}  // namespace ov9d
