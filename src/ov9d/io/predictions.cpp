#include "ov9d/io/predictions.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "ov9d/core/error.h"
#include "ov9d/core/transform.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {
namespace {

Json prediction_json(const Prediction& p) {
    Json j = Json::object();
    j["scene"] = p.scene;
    j["split"] = p.split;
    j["im_id"] = p.im_id;
    j["gt_index"] = p.gt_index;
    j["obj_id"] = p.obj_id;
    j["category"] = p.category;
    j["status"] = fit_status_name(p.fit.status);
    j["detail"] = p.fit.detail;
    j["points"] = p.fit.points;
    j["inliers"] = p.fit.inliers;
    j["time_s"] = p.time_s;
    if (p.fit.ok()) {
        j["R"] = to_json_array(p.fit.pose.R);
        j["t"] = to_json_array(p.fit.pose.t);
        j["size"] = to_json_array(p.fit.pose.size);
        j["score"] = p.fit.score;
    } else {
        j["R"] = nullptr;
        j["t"] = nullptr;
        j["size"] = nullptr;
        j["score"] = 0.0;
    }
    return j;
}

// "status" as one of FitStatus's names and "detail" beside it. Another tool's reason, a name
// this version does not know, is kept as Other with its text (and detail) as the detail.
void read_status(JsonReader& f, InstanceFit* fit) {
    const std::string status = f.string("status", "ok");
    std::string detail = f.string("detail", "");
    fit->status = fit_status_from_name(status);
    if (fit->status == FitStatus::Other && status != fit_status_name(FitStatus::Other))
        detail = detail.empty() ? status : status + ": " + detail;
    fit->detail = std::move(detail);
}

}  // namespace

std::string predictions_json_text(const PredictionsFile& file) {
    // One prediction per line, so two runs diff line by line (as bop_toolkit's files).
    std::string out = "{\n  \"method\": " + dump_python_json(file.method) + ",\n";
    out += "  \"options\": " + dump_python_json(file.options) + ",\n";
    out += "  \"predictions\": [";
    for (std::size_t i = 0; i < file.predictions.size(); ++i) {
        out += i ? ",\n    " : "\n    ";
        out += dump_python_json(prediction_json(file.predictions[i]));
    }
    out += file.predictions.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

void write_predictions_json(const std::string& path, const PredictionsFile& file) {
    write_file_atomic(path, predictions_json_text(file));
}

PredictionsFile parse_predictions_json(const Json& json, const std::string& source) {
    // Other tools' files may carry more: reported, not refused.
    JsonReader top(json, source, UnknownKeys::Warn);
    if (!json.is_object()) throw Error(source, "expected an object with \"predictions\"");
    PredictionsFile file;
    file.source = source;
    file.method = top.string("method", "");
    if (const Json* options = top.get("options")) file.options = *options;
    if (!top.has("predictions") || !top.at("predictions").is_array())
        throw Error(source, "expected \"predictions\": an array");
    for (JsonReader& f : top.elements("predictions")) {
        f.expect_object();
        Prediction p;
        p.scene = f.string("scene");
        p.has_split = f.has("split");
        p.split = f.string("split", "");
        p.category = f.string("category", "");
        p.im_id = f.integer("im_id");
        p.gt_index = f.integer("gt_index");
        p.obj_id = f.integer("obj_id");
        read_status(f, &p.fit);
        p.fit.score = f.number("score", 1.0);
        p.fit.points = f.integer("points", 0);
        p.fit.inliers = f.integer("inliers", 0);
        p.time_s = f.number("time_s", 0.0);
        if (p.fit.ok()) {
            p.fit.pose.R = f.rotation("R");
            p.fit.pose.t = f.vec3("t");
            p.fit.pose.size = f.vec3("size");
            if (!(p.fit.pose.size.minCoeff() >= 0)) f.fail("size", "has a negative extent");
        } else {
            // A failed prediction's pose is null; whatever it holds is not used.
            for (const char* key : {"R", "t", "size"}) f.get(key);
        }
        file.predictions.push_back(std::move(p));
    }
    top.finish();
    return file;
}

PredictionsFile read_predictions_json(const std::string& path) {
    return parse_predictions_json(read_json(path), path);
}

PredictionIndex::PredictionIndex(
    const std::vector<Prediction>& predictions,
    const std::vector<std::pair<std::string, std::string>>& dataset_scenes,
    const std::string& source) {
    std::map<std::string, std::vector<std::string>> splits_of_scene;
    for (const auto& [split, scene] : dataset_scenes) splits_of_scene[scene].push_back(split);
    for (const Prediction& p : predictions) {
        std::string split = p.split;
        if (!p.has_split) {
            const auto it = splits_of_scene.find(p.scene);
            if (it == splits_of_scene.end()) continue;  // no such scene: matches nothing
            if (it->second.size() > 1) {
                std::string splits;
                for (const std::string& s : it->second)
                    splits += (splits.empty() ? "'" : ", '") + s + "'";
                throw Error(source, "a prediction names scene '" + p.scene +
                                        "' without a split, and the dataset has that scene in "
                                        "splits " +
                                        splits + "; give each prediction its \"split\"");
            }
            split = it->second.front();
        }
        if (!by_instance_.emplace(Key{split, p.scene, p.im_id, p.gt_index}, &p).second)
            throw Error(source, "two predictions for " + (split.empty() ? "" : split + "/") +
                                    p.scene + " im " + std::to_string(p.im_id) + " gt " +
                                    std::to_string(p.gt_index));
    }
}

const Prediction* PredictionIndex::find(const std::string& split, const std::string& scene,
                                        int im_id, int gt_index) const {
    const auto it = by_instance_.find(Key{split, scene, im_id, gt_index});
    return it == by_instance_.end() ? nullptr : it->second;
}

bool scenes_are_numeric(const std::vector<Prediction>& predictions) {
    for (const Prediction& p : predictions) {
        if (p.scene.empty() || p.scene.size() > 9) return false;
        for (char c : p.scene)
            if (c < '0' || c > '9') return false;
    }
    return true;
}

void write_bop_results_csv(const std::string& path, const std::vector<Prediction>& predictions) {
    if (!scenes_are_numeric(predictions))
        throw Error(path, "BOP's results CSV needs numeric scene folders");
    // BOP's time is per image: the sum over its instances.
    std::map<std::pair<std::string, int>, double> image_time;
    for (const Prediction& p : predictions) image_time[{p.scene, p.im_id}] += p.time_s;
    // Numbers in Python's repr, as bop_toolkit's own CSVs print them.
    std::ostringstream out;
    out << "scene_id,im_id,obj_id,score,R,t,time\n";
    for (const Prediction& p : predictions) {
        if (!p.fit.ok()) continue;
        out << std::stoi(p.scene) << ',' << p.im_id << ',' << p.obj_id << ','
            << python_float_repr(p.fit.score) << ',';
        for (int k = 0; k < 9; ++k)
            out << (k ? " " : "") << python_float_repr(p.fit.pose.R(k / 3, k % 3));
        out << ',';
        for (int k = 0; k < 3; ++k) out << (k ? " " : "") << python_float_repr(p.fit.pose.t[k]);
        out << ',' << python_float_repr(image_time[{p.scene, p.im_id}]) << '\n';
    }
    write_file_atomic(path, out.str());
}

}  // namespace ov9d
