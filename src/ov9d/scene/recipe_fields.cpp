#include "ov9d/scene/recipe_fields.h"

#include <cmath>
#include <filesystem>

#include "ov9d/io/json_fields.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

// Bounds in messages as the recipe would write them: 90, not 90.0.
std::string bound_text(double v) {
    if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
    return python_float_repr(v);
}

constexpr ElevationSampling kSamplings[] = {ElevationSampling::BlenderProc, ElevationSampling::Area,
                                            ElevationSampling::Uniform};
constexpr const char* kSamplingNames[] = {"blenderproc", "area", "uniform"};

}  // namespace

const char* elevation_sampling_name(ElevationSampling s) {
    for (size_t i = 0; i < 3; ++i)
        if (kSamplings[i] == s) return kSamplingNames[i];
    return "?";
}

std::array<double, 3> read_triple(JsonReader& o, const char* key,
                                  const std::array<double, 3>& fallback) {
    if (!o.has(key)) return fallback;
    const std::vector<double> v = o.numbers(key, 3);
    return {v[0], v[1], v[2]};
}

Range read_range(JsonReader& o, const char* key, const Range& fallback) {
    const Json* v = o.get(key);
    return v ? as_range(o, *v, key) : fallback;
}

Range as_range(const JsonReader& o, const Json& v, const std::string& name) {
    Range r;
    if (v.is_number()) {
        r.lo = r.hi = o.as_number(v, name);
    } else if (v.is_array() && v.size() == 2) {
        const std::vector<double> lohi = o.as_numbers(v, name, 2);
        r.lo = lohi[0];
        r.hi = lohi[1];
    } else {
        o.fail(name, "is " + describe_json_type(v) + ", expected a number or [lo, hi]");
    }
    if (r.lo > r.hi)
        o.fail(name, "is [" + python_float_repr(r.lo) + ", " + python_float_repr(r.hi) +
                         "]: lo is above hi");
    return r;
}

Range read_integer_range(JsonReader& o, const char* key, const Range& fallback, int min, int max) {
    const Range r = read_range(o, key, fallback);
    if (r.lo < min || r.hi > max || r.lo != std::floor(r.lo) || r.hi != std::floor(r.hi))
        o.fail(key, "must be whole numbers in [" + std::to_string(min) + ", " +
                        std::to_string(max) + "]");
    return r;
}

ColorRange read_color_range(JsonReader& o, const char* key, const ColorRange& fallback) {
    const std::string k = key, k_min = k + "_min", k_max = k + "_max";
    ColorRange c;
    c.lo = read_triple(o, k_min.c_str(), fallback.lo);
    c.hi = read_triple(o, k_max.c_str(), fallback.hi);
    for (int i = 0; i < 3; ++i) {
        if (c.lo[size_t(i)] < 0 || c.hi[size_t(i)] < 0)
            o.fail(k_min, "and " + k_max + " must not be negative");
        if (c.lo[size_t(i)] > c.hi[size_t(i)])
            o.fail(k_min, "is above " + k_max + " in channel " + std::to_string(i));
    }
    return c;
}

Camera read_camera(JsonReader o) {
    Camera cam = ycbv_camera();
    const std::string preset = o.string("preset", "ycbv");
    const Json* K = o.get("K");
    const int width = o.integer("width", 0), height = o.integer("height", 0);
    if (preset != "ycbv") o.fail("preset", "is '" + preset + "'; the known preset is 'ycbv'");
    if (K) {
        if (!K->is_array() || K->size() != 9)
            o.fail("K", "is " + describe_json_type(*K) + ", expected 9 numbers (row-major 3×3)");
        for (int i = 0; i < 9; ++i) {
            if (!(*K)[size_t(i)].is_number()) o.fail("K", "has a non-number");
            cam.K(i / 3, i % 3) = (*K)[size_t(i)].get<double>();
        }
        if (!(cam.fx() > 0) || !(cam.fy() > 0) || cam.K(0, 1) != 0 || cam.K(1, 0) != 0 ||
            cam.K(2, 0) != 0 || cam.K(2, 1) != 0 || cam.K(2, 2) != 1)
            o.fail("K", "must be [fx, 0, cx, 0, fy, cy, 0, 0, 1] with fx, fy > 0");
        if (width < 1 || height < 1) o.fail("K", "needs width and height");
        cam.width = width;
        cam.height = height;
    } else if (width != 0 || height != 0) {
        if (width < 1 || height < 1) o.fail("width", "and height must both be positive");
        // The preset's field of view at another size: K scales with the image.
        cam.K.row(0) *= double(width) / cam.width;
        cam.K.row(1) *= double(height) / cam.height;
        cam.width = width;
        cam.height = height;
    }
    if (cam.width > 16384 || cam.height > 16384)
        o.fail("width", "and height must be at most 16384");
    return cam;
}

void read_render_settings(JsonReader& o, ImageRecipe* r) {
    r->spp = o.integer("spp", r->spp);
    if (r->spp < 1 || r->spp > 65536) o.fail("spp", "must be in [1, 65536]");
    r->max_depth = o.integer("max_depth", r->max_depth);
    if (r->max_depth < 1 || r->max_depth > 64) o.fail("max_depth", "must be in [1, 64]");
    r->clamp_indirect = o.number("clamp_indirect", r->clamp_indirect);
    if (!(r->clamp_indirect >= 0)) o.fail("clamp_indirect", "must not be negative (0 = off)");
    if (o.has("pixel_filter")) {
        JsonReader f = o.child("pixel_filter");
        r->pixel_filter = f.string("type");
        if (r->pixel_filter == "box") {
            r->pixel_filter_width = f.number("width", 1.0);
            if (r->pixel_filter_width != 1.0)
                f.fail("width", "of the box filter must be 1 (the pixel's own square)");
        } else if (r->pixel_filter == "blackman_harris") {
            // Cycles' default: its filter_width 1.5, which it doubles for Blackman–Harris.
            r->pixel_filter_width = f.number("width", 3.0);
            if (!(r->pixel_filter_width > 0 && r->pixel_filter_width <= 3))
                f.fail("width", "must be in (0, 3] pixels");
        } else {
            f.fail("type", "must be 'box' or 'blackman_harris'");
        }
    }
    if (o.has("adaptive_sampling")) {
        JsonReader a = o.child("adaptive_sampling");
        r->adaptive_error = a.string("error", r->adaptive_error);
        r->noise_threshold = a.number("noise_threshold");
        if (r->adaptive_error == "pixel") {
            if (!(r->noise_threshold > 0 && r->noise_threshold <= 1))
                a.fail("noise_threshold", "must be in (0, 1] (Cycles' default is 0.01)");
        } else if (r->adaptive_error == "frame") {
            if (!(r->noise_threshold > 0 && r->noise_threshold <= 255))
                a.fail("noise_threshold", "must be in (0, 255] 8-bit levels with error 'frame'");
        } else {
            a.fail("error", "must be 'pixel' or 'frame'");
        }
        r->adaptive_min_spp = a.integer("min_spp", r->adaptive_min_spp);
        if (r->adaptive_min_spp < 2 || r->adaptive_min_spp > r->spp)
            a.fail("min_spp", "must be in [2, spp] (spp = " + std::to_string(r->spp) +
                                  "): a pixel needs two samples for a variance");
    }
    r->depth_scale = o.number("depth_scale", r->depth_scale);
    if (!(r->depth_scale > 0)) o.fail("depth_scale", "must be positive");
    r->rgb = o.string("rgb", r->rgb);
    if (r->rgb != "jpg" && r->rgb != "png") o.fail("rgb", "must be 'jpg' or 'png'");
    r->seed = o.unsigned_integer("seed", r->seed);
}

ShellRecipe read_shell(JsonReader& o, const ShellRecipe& fallback) {
    ShellRecipe s;
    s.radius_mm = read_range(o, "radius_mm", fallback.radius_mm);
    require_positive(s.radius_mm, o, "radius_mm");
    s.elevation_deg = read_range(o, "elevation_deg", fallback.elevation_deg);
    require_within(s.elevation_deg, 0, 90, o, "elevation_deg", "degrees (above the floor)");
    s.sampling =
        read_choice(o, "elevation_sampling", fallback.sampling, kSamplings, kSamplingNames);
    if (s.sampling == ElevationSampling::BlenderProc && !(s.elevation_deg.lo > 0))
        o.fail("elevation_deg", "must be above 0 with elevation_sampling 'blenderproc'");
    return s;
}

void add_shell_json(const ShellRecipe& s, Json& object) {
    object["radius_mm"] = to_json(s.radius_mm);
    object["elevation_deg"] = to_json(s.elevation_deg);
    object["elevation_sampling"] = elevation_sampling_name(s.sampling);
}

std::string read_split(JsonReader& o, const std::string& fallback) {
    const std::string split = o.string("split", fallback);
    if (split.empty() || split.find('/') != std::string::npos || split[0] == '.')
        o.fail("split", "must be a plain folder name");
    return split;
}

void require_positive(const Range& r, JsonReader& o, const char* key) {
    if (!(r.lo > 0)) o.fail(key, "must be positive");
}

void require_non_negative(const Range& r, JsonReader& o, const char* key) {
    if (!(r.lo >= 0)) o.fail(key, "must not be negative");
}

void require_within(const Range& r, double lo, double hi, JsonReader& o, const char* key,
                    const char* unit) {
    if (r.lo < lo || r.hi > hi)
        o.fail(key, "must lie within [" + bound_text(lo) + ", " + bound_text(hi) + "]" +
                        (*unit ? std::string(" ") + unit : std::string()));
}

std::string resolve_recipe_folder(const std::string& folder, const std::string& source) {
    if (folder.empty()) return folder;
    fs::path p(folder);
    if (p.is_relative()) p = fs::path(source).parent_path() / p;
    std::error_code ec;
    const fs::path abs = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return (ec ? p : abs).string();
}

Json to_json(const Range& r) {
    return Json::array({r.lo, r.hi});
}

Json to_json(const std::array<double, 3>& a) {
    return Json::array({a[0], a[1], a[2]});
}

void add_color_json(Json& object, const char* key, const ColorRange& c) {
    object[std::string(key) + "_min"] = to_json(c.lo);
    object[std::string(key) + "_max"] = to_json(c.hi);
}

Json camera_json(const Camera& camera) {
    Json K = Json::array();
    for (int i = 0; i < 9; ++i) K.push_back(camera.K(i / 3, i % 3));
    return Json{{"K", K}, {"width", camera.width}, {"height", camera.height}};
}

void add_render_settings_json(const ImageRecipe& r, Json& object) {
    object["spp"] = r.spp;
    object["max_depth"] = r.max_depth;
    object["clamp_indirect"] = r.clamp_indirect;
    // Written only when not the default box, so that the recipes of datasets made before the
    // key existed, which their run.json holds, still read back to the same JSON.
    if (r.pixel_filter != "box")
        object["pixel_filter"] = {{"type", r.pixel_filter}, {"width", r.pixel_filter_width}};
    if (r.noise_threshold > 0) {
        object["adaptive_sampling"] = {{"noise_threshold", r.noise_threshold},
                                       {"min_spp", r.adaptive_min_spp}};
        // Like pixel_filter: the default unwritten, so earlier recipes read back the same.
        if (r.adaptive_error != "pixel") object["adaptive_sampling"]["error"] = r.adaptive_error;
    }
    object["depth_scale"] = r.depth_scale;
    object["rgb"] = r.rgb;
    object["seed"] = r.seed;
}

}  // namespace ov9d
