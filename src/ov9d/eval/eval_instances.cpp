#include "ov9d/eval/eval_instances.h"

#include <optional>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "ov9d/core/error.h"
#include "ov9d/eval/symmetric_iou.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/objects_json.h"

namespace ov9d {

void compute_errors(std::vector<EvalInstance>* instances,
                    const std::map<int, SymmetryModel>& symmetries, IouKind iou_kind, int threads) {
    std::optional<tbb::global_control> limit;
    if (threads > 0)
        limit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    tbb::parallel_for(std::size_t(0), instances->size(), [&](std::size_t i) {
        EvalInstance& e = (*instances)[i];
        if (!e.posed) return;
        const SymmetryModel& sym = symmetries.at(e.obj_id);
        const RigidTransform gt = e.gt.cam_from_model(), pred = e.pred.cam_from_model();
        const PoseError err = symmetric_pose_error(sym, gt, pred);
        e.rotation_deg = err.rotation_deg;
        e.translation_mm = err.translation_mm;
        e.iou = symmetric_iou(sym, e.gt, e.pred, iou_kind);
        e.relative = gt.inverse() * pred;
    });
}

namespace {

// One annotated instance with its ground-truth box and the prediction made for it, if any.
EvalInstance annotated_instance(const std::string& split, const std::string& scene, int im_id,
                                int gt_index, const SceneGtInstance& gt, const ObjectInfo& model,
                                const std::map<int, std::string>& categories,
                                const SymmetryModel& symmetry, const Prediction* pred) {
    EvalInstance e;
    e.split = split;
    e.scene = scene;
    e.im_id = im_id;
    e.gt_index = gt_index;
    e.obj_id = gt.obj_id;
    auto c = categories.find(gt.obj_id);
    e.category = c != categories.end() ? c->second : "obj_" + std::to_string(gt.obj_id);
    e.symmetry_class = symmetry.symmetry_class;
    e.gt = box_pose(model, gt.cam_from_model);
    if (pred) {
        e.status = fit_status_name(pred->fit.status);
        e.posed = pred->fit.ok();
        e.pred = pred->fit.pose;
        e.score = pred->fit.score;
    } else {
        e.status = "no prediction";
    }
    return e;
}

}  // namespace

EvalInput match_predictions(const std::string& dataset, const PredictionsFile& predictions,
                            IouKind iou_kind, int threads) {
    DatasetLayout layout;
    layout.root = dataset;
    const std::string info_path = layout.models_info_json();
    const ModelsInfo models = read_models_info(info_path);
    const std::map<int, std::string> categories = read_object_categories(dataset);
    const auto scenes = list_scene_dirs(dataset);
    if (scenes.empty()) throw Error(dataset, "no scene folders (with scene_gt.json) found");
    const PredictionIndex index(predictions.predictions, scenes, predictions.source);

    EvalInput input;
    std::size_t matched = 0;
    for (const auto& [split, scene] : scenes) {
        const std::string gt_path = layout.scene_file(split, scene, "scene_gt.json");
        for (const auto& [im_id, gts] : read_scene_gt(gt_path)) {
            for (std::size_t g = 0; g < gts.size(); ++g) {
                const int obj_id = gts[g].obj_id;
                auto model = models.find(obj_id);
                if (model == models.end())
                    throw Error(info_path,
                                "no entry for obj_id " + std::to_string(obj_id) + " of " + gt_path);
                if (!input.symmetries.count(obj_id))
                    input.symmetries[obj_id] = symmetry_model(model->second);
                const Prediction* pred = index.find(split, scene, im_id, int(g));
                if (pred) {
                    ++matched;
                    if (pred->obj_id != obj_id) ++input.obj_id_mismatches;
                }
                input.instances.push_back(annotated_instance(split, scene, im_id, int(g), gts[g],
                                                             model->second, categories,
                                                             input.symmetries[obj_id], pred));
            }
        }
    }
    input.unmatched_predictions = int(predictions.predictions.size() - matched);
    compute_errors(&input.instances, input.symmetries, iou_kind, threads);
    return input;
}

}  // namespace ov9d
