#include "ov9d/eval/visualize.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "ov9d/core/error.h"
#include "ov9d/estimate/nocs_source.h"
#include "ov9d/estimate/predictions.h"
#include "ov9d/eval/pose_overlay.h"
#include "ov9d/eval/symmetry_model.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/contact_sheet.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/image_file.h"
#include "ov9d/io/preview.h"

namespace fs = std::filesystem;

namespace ov9d {
namespace {

std::string color_image_path(const fs::path& scene, int im_id) {
    for (const char* ext : {".png", ".jpg", ".jpeg"}) {
        const fs::path p = scene / "rgb" / (bop_image_stem(im_id) + ext);
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) return p.string();
    }
    throw Error((scene / "rgb" / (bop_image_stem(im_id) + ".png")).string(),
                "no RGB image for image " + std::to_string(im_id));
}

using Key = std::tuple<std::string, std::string, int, int>;

}  // namespace

VisReport visualize_dataset(const VisJob& job) {
    const ModelsInfo models =
        read_models_info((fs::path(job.dataset) / "models" / "models_info.json").string());
    std::map<Key, Prediction> predictions;
    if (!job.predictions.empty())
        for (Prediction& p : read_predictions_json(job.predictions).predictions)
            predictions[{p.split, p.scene, p.im_id, p.gt_index}] = std::move(p);
    const bool with_pred = !job.predictions.empty() || !job.pred_nocs.empty();

    const auto scenes = list_scene_dirs(job.dataset);
    std::set<std::string> wanted(job.scenes.begin(), job.scenes.end());
    for (const std::string& s : wanted)
        if (std::none_of(scenes.begin(), scenes.end(),
                         [&](const auto& p) { return p.second == s; }))
            throw Error(job.dataset, "no scene '" + s + "'");
    VisReport report;
    for (const auto& [split, scene] : scenes) {
        if (!wanted.empty() && !wanted.count(scene)) continue;
        const fs::path dir =
            split.empty() ? fs::path(job.dataset) / scene : fs::path(job.dataset) / split / scene;
        const SceneGt gt = read_scene_gt((dir / "scene_gt.json").string());
        const SceneCameras cameras = read_scene_camera((dir / "scene_camera.json").string());
        std::vector<int> ims;
        if (!job.im_ids.empty()) {
            for (int im : job.im_ids)
                if (!gt.count(im))
                    throw Error((dir / "scene_gt.json").string(), "no image " + std::to_string(im));
            ims = job.im_ids;
        } else {
            for (const auto& [im, instances] : gt)
                if (int(ims.size()) < job.max_images) ims.push_back(im);
        }
        const fs::path out_dir =
            split.empty() ? fs::path(job.out) / scene : fs::path(job.out) / split / scene;
        std::error_code ec;
        fs::create_directories(out_dir, ec);
        if (ec) throw Error(out_dir.string(), "cannot create the folder: " + ec.message());

        std::vector<ContactSheetRow> rows;
        for (int im : ims) {
            const SceneCamera& camera = cameras.at(im);
            Rgb8Image overlay = read_rgb_image(color_image_path(dir, im));
            const DepthImage depth =
                read_depth_png((dir / "depth" / (bop_image_stem(im) + ".png")).string());
            const NocsImage gt_nocs = read_dataset_nocs(dir.string(), im);
            NocsImage pred_nocs{gt_nocs.width, gt_nocs.height, 3,
                                std::vector<float>(gt_nocs.pixels.size(), 0.0f)};
            std::vector<OverlayBox> boxes;
            const auto& instances = gt.at(im);
            for (std::size_t g = 0; g < instances.size(); ++g) {
                const ObjectInfo& info = models.at(instances[g].obj_id);
                boxes.push_back({box_pose(info, instances[g].cam_from_model), {0.1f, 0.9f, 0.1f}});
                auto p = predictions.find(Key{split, scene, im, int(g)});
                const bool posed = p != predictions.end() && p->second.fit.ok;
                if (posed) boxes.push_back({p->second.fit.pose, {0.2f, 0.4f, 1.0f}});
                if (!with_pred) continue;
                const MaskImage mask = read_mask_png(
                    (dir / "mask_visib" / (bop_instance_stem(im, int(g)) + ".png")).string());
                if (!job.pred_nocs.empty()) {
                    const std::string file =
                        find_predicted_nocs(job.pred_nocs, split, scene, im, int(g));
                    if (file.empty()) continue;
                    const NocsImage n = read_predicted_nocs(file);
                    if (n.width != pred_nocs.width || n.height != pred_nocs.height) continue;
                    for (int v = 0; v < n.height; ++v)
                        for (int u = 0; u < n.width; ++u)
                            if (mask.at(u, v))
                                for (int c = 0; c < 3; ++c) pred_nocs.at(u, v, c) = n.at(u, v, c);
                } else if (posed) {
                    add_pose_nocs(depth, camera.depth_scale, camera.K, mask, p->second.fit.pose,
                                  &pred_nocs);
                }
            }
            draw_boxes(&overlay, camera.K, boxes);
            std::vector<Rgb8Image> panels = {overlay, nocs_to_rgb8(gt_nocs)};
            std::vector<std::string> labels = {
                with_pred ? "boxes: truth green, prediction blue" : "boxes: truth", "NOCS (truth)"};
            if (with_pred) {
                panels.push_back(nocs_to_rgb8(pred_nocs));
                labels.push_back(job.pred_nocs.empty() ? "NOCS of the predicted pose"
                                                       : "NOCS (prediction)");
            }
            const std::string file = (out_dir / (bop_image_stem(im) + ".png")).string();
            write_image_file(file, labelled_panels(panels, labels), "png", "", "vis PNG");
            report.files.push_back(file);
            ++report.images;
            rows.push_back({"im " + std::to_string(im), panels});
        }
        if (!rows.empty()) {
            const std::string sheet = (out_dir / "contact_sheet.png").string();
            write_contact_sheet_png(sheet, rows, 160);
            report.contact_sheets.push_back(sheet);
        }
    }
    return report;
}

}  // namespace ov9d
