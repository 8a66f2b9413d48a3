#include "ov9d/io/bop_scene.h"

#include <cmath>

#include "ov9d/core/error.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

namespace {

// BOP's rotations are printed with 6–8 significant digits, so exact orthonormality is too much
// to ask; a mirror, a scale or garbage is well outside this.
constexpr double kRotationTolerance = 1e-3;

// Symmetries only: whole numbers as integers, as BOP's models_info files write them.
Json symmetry_number(double x) {
    if (std::isfinite(x) && x == std::trunc(x) && std::abs(x) < 9007199254740992.0)
        return Json(static_cast<std::int64_t>(x));
    return Json(x);
}

double positive(JsonReader& f, const char* key) {
    const double x = f.number(key);
    if (!(x > 0)) f.fail(key, "is " + python_float_repr(x) + ", expected > 0");
    return x;
}

double non_negative(JsonReader& f, const char* key) {
    const double x = f.number(key);
    if (x < 0) f.fail(key, "is " + python_float_repr(x) + ", expected >= 0");
    return x;
}

int non_negative_integer(JsonReader& f, const char* key) {
    const int i = f.integer(key);
    if (i < 0) f.fail(key, "is " + std::to_string(i) + ", expected a non-negative integer");
    return i;
}

// BOP files may carry keys of other tools: kept, to be written back.
JsonReader bop_entry(const Json& json, const std::string& source, const std::string& context) {
    JsonReader f(json, source, UnknownKeys::Keep, context);
    f.expect_object();
    return f;
}

const Json& array_of_entries(const Json& value, const std::string& source,
                             const std::string& context) {
    if (!value.is_array())
        throw Error(source, context + " is " + describe_json_type(value) +
                                ", expected an array of instances");
    return value;
}

template <typename Map, typename Convert>
Json id_keyed(const Map& map, Convert convert) {
    Json out = Json::object();
    for (const auto& [id, value] : map) out[std::to_string(id)] = convert(value);
    return out;
}

}  // namespace

// --- camera.json -----------------------------------------------------------------------------

CameraJson camera_json_of(const Camera& camera, double depth_scale) {
    CameraJson c;
    c.fx = camera.fx();
    c.fy = camera.fy();
    c.cx = camera.cx();
    c.cy = camera.cy();
    c.width = camera.width;
    c.height = camera.height;
    c.depth_scale = depth_scale;
    return c;
}

CameraJson parse_camera_json(const Json& json, const std::string& source) {
    JsonReader f = bop_entry(json, source, "");
    CameraJson c;
    c.fx = positive(f, "fx");
    c.fy = positive(f, "fy");
    c.cx = f.number("cx");
    c.cy = f.number("cy");
    c.width = f.integer("width");
    c.height = f.integer("height");
    if (c.width <= 0 || c.height <= 0)
        f.fail("image size is " + std::to_string(c.width) + "×" + std::to_string(c.height) +
               ", expected positive width and height");
    c.depth_scale = positive(f, "depth_scale");
    c.extra = f.unread();
    return c;
}

Json to_json(const CameraJson& c) {
    Json out = c.extra.is_object() ? c.extra : Json::object();
    out["cx"] = c.cx;
    out["cy"] = c.cy;
    out["depth_scale"] = c.depth_scale;
    out["fx"] = c.fx;
    out["fy"] = c.fy;
    out["height"] = c.height;
    out["width"] = c.width;
    return out;
}

CameraJson read_camera_json(const std::string& path) {
    return parse_camera_json(read_json(path), path);
}

void write_camera_json(const std::string& path, const CameraJson& camera) {
    write_bop_json(path, to_json(camera));
}

// --- scene_camera.json -----------------------------------------------------------------------

SceneCamera scene_camera_from_json(const Json& json, const std::string& source,
                                   const std::string& context) {
    JsonReader f = bop_entry(json, source, context);
    SceneCamera c;
    c.K = f.matrix3("cam_K");
    c.depth_scale = positive(f, "depth_scale");
    const bool has_R = f.has("cam_R_w2c"), has_t = f.has("cam_t_w2c");
    if (has_R != has_t)
        f.fail(has_R ? "cam_R_w2c without cam_t_w2c" : "cam_t_w2c without cam_R_w2c");
    if (has_R)
        c.cam_from_world =
            RigidTransform{f.rotation("cam_R_w2c", kRotationTolerance), f.vec3("cam_t_w2c")};
    c.extra = f.unread();
    return c;
}

Json to_json(const SceneCamera& c) {
    Json out = c.extra.is_object() ? c.extra : Json::object();
    out["cam_K"] = to_json_array(c.K);
    out["depth_scale"] = c.depth_scale;
    if (c.cam_from_world) {
        out["cam_R_w2c"] = to_json_array(c.cam_from_world->R);
        out["cam_t_w2c"] = to_json_array(c.cam_from_world->t);
    } else {
        out.erase("cam_R_w2c");
        out.erase("cam_t_w2c");
    }
    return out;
}

SceneCameras parse_scene_camera(const Json& json, const std::string& source) {
    SceneCameras cameras;
    for (const auto& [im_id, entry] : id_keyed_entries(json, source, "image id"))
        cameras.emplace(im_id,
                        scene_camera_from_json(*entry, source, "im " + std::to_string(im_id)));
    return cameras;
}

Json to_json(const SceneCameras& cameras) {
    return id_keyed(cameras, [](const SceneCamera& c) { return to_json(c); });
}

SceneCameras read_scene_camera(const std::string& path) {
    return parse_scene_camera(read_json(path), path);
}

void write_scene_camera(const std::string& path, const SceneCameras& cameras) {
    write_bop_json(path, to_json(cameras));
}

// --- scene_gt.json ---------------------------------------------------------------------------

SceneGtInstance scene_gt_instance_from_json(const Json& json, const std::string& source,
                                            const std::string& context) {
    JsonReader f = bop_entry(json, source, context);
    SceneGtInstance g;
    g.obj_id = non_negative_integer(f, "obj_id");
    g.cam_from_model.R = f.rotation("cam_R_m2c", kRotationTolerance);
    g.cam_from_model.t = f.vec3("cam_t_m2c");
    g.extra = f.unread();
    return g;
}

Json to_json(const SceneGtInstance& g) {
    Json out = g.extra.is_object() ? g.extra : Json::object();
    out["cam_R_m2c"] = to_json_array(g.cam_from_model.R);
    out["cam_t_m2c"] = to_json_array(g.cam_from_model.t);
    out["obj_id"] = g.obj_id;
    return out;
}

SceneGt parse_scene_gt(const Json& json, const std::string& source) {
    SceneGt gt;
    for (const auto& [im_id, entry] : id_keyed_entries(json, source, "image id")) {
        const std::string im = "im " + std::to_string(im_id);
        std::vector<SceneGtInstance>& instances = gt[im_id];
        for (const Json& instance : array_of_entries(*entry, source, im))
            instances.push_back(scene_gt_instance_from_json(
                instance, source, im + ", gt " + std::to_string(instances.size())));
    }
    return gt;
}

Json to_json(const SceneGt& gt) {
    return id_keyed(gt, [](const std::vector<SceneGtInstance>& instances) {
        Json out = Json::array();
        for (const SceneGtInstance& g : instances) out.push_back(to_json(g));
        return out;
    });
}

SceneGt read_scene_gt(const std::string& path) {
    return parse_scene_gt(read_json(path), path);
}

void write_scene_gt(const std::string& path, const SceneGt& gt) {
    write_bop_json(path, to_json(gt));
}

// --- scene_gt_info.json ----------------------------------------------------------------------

SceneGtInfo scene_gt_info_from_json(const Json& json, const std::string& source,
                                    const std::string& context) {
    JsonReader f = bop_entry(json, source, context);
    SceneGtInfo g;
    const std::vector<int> bbox_obj = f.integers("bbox_obj", 4);
    const std::vector<int> bbox_visib = f.integers("bbox_visib", 4);
    std::copy(bbox_obj.begin(), bbox_obj.end(), g.bbox_obj.begin());
    std::copy(bbox_visib.begin(), bbox_visib.end(), g.bbox_visib.begin());
    g.px_count_all = non_negative_integer(f, "px_count_all");
    g.px_count_valid = non_negative_integer(f, "px_count_valid");
    g.px_count_visib = non_negative_integer(f, "px_count_visib");
    g.visib_fract = f.number("visib_fract");
    if (!(g.visib_fract >= 0.0 && g.visib_fract <= 1.0))
        f.fail("visib_fract", "is " + python_float_repr(g.visib_fract) + ", expected 0 to 1");
    g.extra = f.unread();
    return g;
}

Json to_json(const SceneGtInfo& g) {
    Json out = g.extra.is_object() ? g.extra : Json::object();
    out["bbox_obj"] = g.bbox_obj;
    out["bbox_visib"] = g.bbox_visib;
    out["px_count_all"] = g.px_count_all;
    out["px_count_valid"] = g.px_count_valid;
    out["px_count_visib"] = g.px_count_visib;
    out["visib_fract"] = g.visib_fract;
    return out;
}

SceneGtInfos parse_scene_gt_info(const Json& json, const std::string& source) {
    SceneGtInfos infos;
    for (const auto& [im_id, entry] : id_keyed_entries(json, source, "image id")) {
        const std::string im = "im " + std::to_string(im_id);
        std::vector<SceneGtInfo>& instances = infos[im_id];
        for (const Json& instance : array_of_entries(*entry, source, im))
            instances.push_back(scene_gt_info_from_json(
                instance, source, im + ", gt " + std::to_string(instances.size())));
    }
    return infos;
}

Json to_json(const SceneGtInfos& infos) {
    return id_keyed(infos, [](const std::vector<SceneGtInfo>& instances) {
        Json out = Json::array();
        for (const SceneGtInfo& g : instances) out.push_back(to_json(g));
        return out;
    });
}

SceneGtInfos read_scene_gt_info(const std::string& path) {
    return parse_scene_gt_info(read_json(path), path);
}

void write_scene_gt_info(const std::string& path, const SceneGtInfos& info) {
    write_bop_json(path, to_json(info));
}

// --- models_info.json ------------------------------------------------------------------------

void read_symmetries(JsonReader& f, ObjectInfo* info_out) {
    ObjectInfo& info = *info_out;
    if (const Json* list = f.get("symmetries_discrete")) {
        if (!list->is_array())
            f.fail("symmetries_discrete",
                   "is " + describe_json_type(*list) + ", expected an array of 4×4 matrices");
        for (size_t i = 0; i < list->size(); ++i) {
            const std::string name = "symmetries_discrete[" + std::to_string(i) + "]";
            const std::vector<double> m = f.as_numbers((*list)[i], name, 16);
            if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
                f.fail(name, "has the last row [" + python_float_repr(m[12]) + ", " +
                                 python_float_repr(m[13]) + ", " + python_float_repr(m[14]) + ", " +
                                 python_float_repr(m[15]) + "], expected [0, 0, 0, 1]");
            RigidTransform T;
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 3; ++c) T.R(r, c) = m[size_t(4 * r + c)];
                T.t[r] = m[size_t(4 * r + 3)];
            }
            if (!is_rotation(T.R, kRotationTolerance))
                f.fail(name, "has a 3×3 part that is not a rotation matrix");
            info.symmetries_discrete.push_back(T);
        }
    }
    for (JsonReader& s : f.elements("symmetries_continuous")) {
        s.expect_object();
        ContinuousSymmetry sym;
        sym.axis = s.vec3("axis");
        sym.offset = s.vec3("offset");
        if (!(sym.axis.norm() > 0)) s.fail("axis", "is zero");
        info.symmetries_continuous.push_back(sym);
    }
}

ObjectInfo models_info_entry_from_json(const Json& json, const std::string& source,
                                       const std::string& context) {
    JsonReader f = bop_entry(json, source, context);
    ObjectInfo info;
    info.diameter_mm = non_negative(f, "diameter");
    info.bbox_min_mm = {f.number("min_x"), f.number("min_y"), f.number("min_z")};
    info.bbox_size_mm = {non_negative(f, "size_x"), non_negative(f, "size_y"),
                         non_negative(f, "size_z")};

    read_symmetries(f, &info);
    return info;
}

void symmetries_to_json(const ObjectInfo& info, Json* out_object) {
    Json& out = *out_object;
    if (!info.symmetries_discrete.empty()) {
        Json list = Json::array();
        for (const RigidTransform& T : info.symmetries_discrete) {
            Json m = Json::array();
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 3; ++c) m.push_back(symmetry_number(T.R(r, c)));
                m.push_back(symmetry_number(T.t[r]));
            }
            for (int v : {0, 0, 0, 1}) m.push_back(v);
            list.push_back(std::move(m));
        }
        out["symmetries_discrete"] = std::move(list);
    }
    if (!info.symmetries_continuous.empty()) {
        Json list = Json::array();
        for (const ContinuousSymmetry& s : info.symmetries_continuous) {
            Json axis = Json::array(), offset = Json::array();
            for (int k = 0; k < 3; ++k) {
                axis.push_back(symmetry_number(s.axis[k]));
                offset.push_back(symmetry_number(s.offset[k]));
            }
            Json entry = Json::object();
            entry["axis"] = std::move(axis);
            entry["offset"] = std::move(offset);
            list.push_back(std::move(entry));
        }
        out["symmetries_continuous"] = std::move(list);
    }
}

Json models_info_entry_to_json(const ObjectInfo& info) {
    Json out = Json::object();
    out["diameter"] = info.diameter_mm;
    out["min_x"] = info.bbox_min_mm.x();
    out["min_y"] = info.bbox_min_mm.y();
    out["min_z"] = info.bbox_min_mm.z();
    out["size_x"] = info.bbox_size_mm.x();
    out["size_y"] = info.bbox_size_mm.y();
    out["size_z"] = info.bbox_size_mm.z();
    symmetries_to_json(info, &out);
    return out;
}

ModelsInfo parse_models_info(const Json& json, const std::string& source) {
    ModelsInfo models;
    for (const auto& [obj_id, entry] : id_keyed_entries(json, source, "object id")) {
        ObjectInfo info =
            models_info_entry_from_json(*entry, source, "obj " + std::to_string(obj_id));
        info.obj_id = obj_id;
        models.emplace(obj_id, std::move(info));
    }
    return models;
}

Json to_json(const ModelsInfo& info) {
    return id_keyed(info, [](const ObjectInfo& o) { return models_info_entry_to_json(o); });
}

ModelsInfo read_models_info(const std::string& path) {
    return parse_models_info(read_json(path), path);
}

void write_models_info(const std::string& path, const ModelsInfo& info) {
    write_bop_json(path, to_json(info));
}

}  // namespace ov9d
