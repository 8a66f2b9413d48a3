// predictions.json: one 9D pose (or the reason there is none) per annotated instance, the
// estimator's output and the evaluator's input; and BOP's results CSV for numeric scenes.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "ov9d/io/bop_json.h"
#include "ov9d/io/instance_fit.h"

namespace ov9d {

struct Prediction {
    std::string split;      // "" when scenes sit at the dataset root
    bool has_split = true;  // false: the file named no split (matched by scene name alone)
    std::string scene;      // scene folder name
    int im_id = 0;
    int gt_index = 0;
    int obj_id = 0;
    std::string category;  // objects.json's, "" when the dataset has none
    InstanceFit fit;       // status, detail, pose (cam_from_model, mm), score, points, inliers
    double time_s = 0.0;   // fitting time of this instance (not reading the images)
};

struct PredictionsFile {
    std::string source;  // the file it was read from, for messages ("" when made in memory)
    std::string method;  // "pca" or "nocs"
    Json options = Json::object();
    std::vector<Prediction> predictions;
};

// {"method", "options", "predictions": [{"scene", "split", "im_id", "gt_index", "obj_id",
// "category", "score", "R" (9, row-major), "t" (mm), "size" (mm), "time_s", "status" (a
// FitStatus name: "ok" or the reason there is no pose), "detail" (the reason in words, "" when
// ok), "points", "inliers"}, …]}, one prediction per line, keys sorted; R, t and size are null
// and score 0 when status is not "ok". Written atomically.
void write_predictions_json(const std::string& path, const PredictionsFile& file);
std::string predictions_json_text(const PredictionsFile& file);

// Reads what write_predictions_json writes (split, category, status ("ok" when absent), detail,
// points, inliers, time_s, method and options may be absent: other tools' files; a status that
// is no FitStatus name is read as Other, the text kept in detail). Throws ov9d::Error naming the
// file and the entry on a missing key, a wrong type, a non-rotation R, a non-finite number, or an
// "ok" prediction without a pose.
PredictionsFile read_predictions_json(const std::string& path);
PredictionsFile parse_predictions_json(const Json& json, const std::string& source);

// The predictions of a file by the dataset instance each is for: (split, scene, im_id,
// gt_index), or, for a prediction that names no split, the one split holding a scene of that
// name. Throws ov9d::Error naming the file (`source`) on two predictions for one instance, and
// on a split-less prediction whose scene name stands in several splits of the dataset.
class PredictionIndex {
  public:
    // Keeps pointers into `predictions`, which must outlive the index.
    PredictionIndex(const std::vector<Prediction>& predictions,
                    const std::vector<std::pair<std::string, std::string>>& dataset_scenes,
                    const std::string& source);
    PredictionIndex(std::vector<Prediction>&& temporary,
                    const std::vector<std::pair<std::string, std::string>>& dataset_scenes,
                    const std::string& source) = delete;
    // The prediction for an instance, or nullptr.
    const Prediction* find(const std::string& split, const std::string& scene, int im_id,
                           int gt_index) const;

  private:
    using Key = std::tuple<std::string, std::string, int, int>;
    std::map<Key, const Prediction*> by_instance_;
};

// True when every scene name is a number (BOP's scene ids), so BOP's CSV can name them.
bool scenes_are_numeric(const std::vector<Prediction>& predictions);
// BOP's results format: "scene_id,im_id,obj_id,score,R,t,time", R and t space-separated, time
// the image's total (as BOP asks); failed predictions are left out. Requires numeric scenes.
void write_bop_results_csv(const std::string& path, const std::vector<Prediction>& predictions);

}  // namespace ov9d
