#include "ov9d/estimate/predictions.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "ov9d/core/error.h"
#include "ov9d/core/transform.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/json_fields.h"

namespace ov9d {
namespace {

Json numbers_json(const double* v, int n) {
    Json a = Json::array();
    for (int i = 0; i < n; ++i) a.push_back(v[i]);
    return a;
}

Json prediction_json(const Prediction& p) {
    Json j = Json::object();
    j["scene"] = p.scene;
    j["split"] = p.split;
    j["im_id"] = p.im_id;
    j["gt_index"] = p.gt_index;
    j["obj_id"] = p.obj_id;
    j["category"] = p.category;
    j["status"] = p.fit.status;
    j["points"] = p.fit.points;
    j["inliers"] = p.fit.inliers;
    j["time_s"] = p.time_s;
    if (p.fit.ok) {
        const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = p.fit.pose.R;
        j["R"] = numbers_json(R.data(), 9);
        j["t"] = numbers_json(p.fit.pose.t.data(), 3);
        j["size"] = numbers_json(p.fit.pose.size.data(), 3);
        j["score"] = p.fit.score;
    } else {
        j["R"] = nullptr;
        j["t"] = nullptr;
        j["size"] = nullptr;
        j["score"] = 0.0;
    }
    return j;
}

std::string string_field(const JsonFields& f, const char* key, bool required) {
    if (!f.has(key)) {
        if (required) f.fail(std::string("lacks \"") + key + "\"");
        return "";
    }
    const Json& v = f.at(key);
    if (!v.is_string())
        f.fail(std::string(key) + " is " + describe_json_type(v) + ", expected a string");
    return v.get<std::string>();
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
    if (!json.is_object()) throw Error(source, "expected an object with \"predictions\"");
    JsonFields top(json, source, "");
    PredictionsFile file;
    file.method = string_field(top, "method", false);
    if (top.has("options")) file.options = top.at("options");
    if (!top.has("predictions") || !top.at("predictions").is_array())
        throw Error(source, "expected \"predictions\": an array");
    const Json& list = top.at("predictions");
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string context = "prediction " + std::to_string(i);
        if (!list[i].is_object()) throw Error(source, context + ": expected an object");
        JsonFields f(list[i], source, context);
        Prediction p;
        p.scene = string_field(f, "scene", true);
        p.split = string_field(f, "split", false);
        p.category = string_field(f, "category", false);
        p.im_id = f.integer("im_id");
        p.gt_index = f.integer("gt_index");
        p.obj_id = f.integer("obj_id");
        p.fit.status = string_field(f, "status", false);
        if (!f.has("status")) p.fit.status = "ok";
        p.fit.ok = p.fit.status == "ok";
        p.fit.score = f.has("score") ? f.number("score") : 1.0;
        p.fit.points = f.has("points") ? f.integer("points") : 0;
        p.fit.inliers = f.has("inliers") ? f.integer("inliers") : 0;
        p.time_s = f.has("time_s") ? f.number("time_s") : 0.0;
        if (p.fit.ok) {
            const std::vector<double> R = f.numbers("R", 9), t = f.numbers("t", 3),
                                      size = f.numbers("size", 3);
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 3; ++c) p.fit.pose.R(r, c) = R[3 * r + c];
                p.fit.pose.t[r] = t[r];
                p.fit.pose.size[r] = size[r];
            }
            if (!is_rotation(p.fit.pose.R, 1e-3)) f.fail("R is not a rotation");
            if (!(p.fit.pose.size.minCoeff() >= 0)) f.fail("size has a negative extent");
        }
        file.predictions.push_back(std::move(p));
    }
    return file;
}

PredictionsFile read_predictions_json(const std::string& path) {
    return parse_predictions_json(read_json(path), path);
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
        if (!p.fit.ok) continue;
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
