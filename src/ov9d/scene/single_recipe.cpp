#include "ov9d/scene/single_recipe.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "ov9d/core/error.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

// Recipe values beyond JSON's types, on the shared typed reader (so errors name the key path).
std::array<double, 3> triple(JsonReader& o, const char* key,
                             const std::array<double, 3>& fallback) {
    if (!o.has(key)) return fallback;
    const std::vector<double> v = o.numbers(key, 3);
    return {v[0], v[1], v[2]};
}

// A number or [lo, hi] with lo ≤ hi.
Range range(JsonReader& o, const char* key, const Range& fallback) {
    const Json* v = o.get(key);
    if (!v) return fallback;
    Range r;
    if (v->is_number()) {
        r.lo = r.hi = o.as_number(*v, key);
    } else if (v->is_array() && v->size() == 2) {
        const std::vector<double> lohi = o.as_numbers(*v, key, 2);
        r.lo = lohi[0];
        r.hi = lohi[1];
    } else {
        o.fail(key, "is " + describe_json_type(*v) + ", expected a number or [lo, hi]");
    }
    if (r.lo > r.hi)
        o.fail(key, "is [" + python_float_repr(r.lo) + ", " + python_float_repr(r.hi) +
                        "]: lo is above hi");
    return r;
}

// JSON: "<key>_min" and "<key>_max" arrays of 3.
ColorRange color_range(JsonReader& o, const char* key, const ColorRange& fallback) {
    const std::string k = key, k_min = k + "_min", k_max = k + "_max";
    ColorRange c;
    c.lo = triple(o, k_min.c_str(), fallback.lo);
    c.hi = triple(o, k_max.c_str(), fallback.hi);
    for (int i = 0; i < 3; ++i) {
        if (c.lo[size_t(i)] < 0 || c.hi[size_t(i)] < 0)
            o.fail(k_min, "and " + k_max + " must not be negative");
        if (c.lo[size_t(i)] > c.hi[size_t(i)])
            o.fail(k_min, "is above " + k_max + " in channel " + std::to_string(i));
    }
    return c;
}

void require(bool ok, JsonReader& o, const char* key, const char* what) {
    if (!ok) o.fail(key, what);
}

std::string resolve_folder(const std::string& folder, const std::string& source) {
    if (folder.empty()) return folder;
    fs::path p(folder);
    if (p.is_relative()) p = fs::path(source).parent_path() / p;
    std::error_code ec;
    const fs::path abs = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return (ec ? p : abs).string();
}

Camera parse_camera(JsonReader o) {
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
    } else {
        if (width != 0 || height != 0) {
            if (width < 1 || height < 1) o.fail("width", "and height must both be positive");
            // The preset's field of view at another size: K scales with the image.
            cam.K.row(0) *= double(width) / cam.width;
            cam.K.row(1) *= double(height) / cam.height;
            cam.width = width;
            cam.height = height;
        }
    }
    if (cam.width > 16384 || cam.height > 16384)
        o.fail("width", "and height must be at most 16384");
    return cam;
}

void require_positive(const Range& r, JsonReader& o, const char* key) {
    if (!(r.lo > 0)) o.fail(key, "must be positive");
}

void require_elevation(const Range& r, JsonReader& o, const char* key) {
    if (r.lo < -90 || r.hi > 90) o.fail(key, "must lie within [-90, 90] degrees");
}

LightsRecipe parse_lights(JsonReader o) {
    LightsRecipe l;
    l.count = range(o, "count", l.count);
    if (l.count.lo < 0 || l.count.hi > 64 || l.count.lo != std::floor(l.count.lo) ||
        l.count.hi != std::floor(l.count.hi))
        o.fail("count", "must be whole numbers in [0, 64]");
    const std::string type = o.string("type", "rect");
    if (type == "rect")
        l.type = LightType::Rect;
    else if (type == "point")
        l.type = LightType::Point;
    else
        o.fail("type", "is '" + type + "', expected 'rect' or 'point'");
    l.distance = range(o, "distance", l.distance);
    require_positive(l.distance, o, "distance");
    l.elevation_deg = range(o, "elevation_deg", l.elevation_deg);
    require_elevation(l.elevation_deg, o, "elevation_deg");
    l.size = range(o, "size", l.size);
    require_positive(l.size, o, "size");
    l.power = range(o, "power", l.power);
    if (l.power.lo < 0) o.fail("power", "must not be negative");
    l.color = color_range(o, "color", l.color);
    return l;
}

EnvironmentRecipe parse_environment(JsonReader o, const std::string& source) {
    EnvironmentRecipe e;
    e.radiance = range(o, "radiance", e.radiance);
    if (e.radiance.lo < 0) o.fail("radiance", "must not be negative");
    e.maps_folder = resolve_folder(o.string("maps", ""), source);
    e.map_strength = range(o, "map_strength", e.map_strength);
    if (e.map_strength.lo < 0) o.fail("map_strength", "must not be negative");
    return e;
}

BackgroundRecipe parse_background(JsonReader o, const std::string& source) {
    BackgroundRecipe b;
    const std::string type = o.string("type", "constant");
    if (type == "environment")
        b.type = BackgroundType::Environment;
    else if (type == "constant")
        b.type = BackgroundType::Constant;
    else if (type == "images")
        b.type = BackgroundType::Images;
    else if (type == "ground")
        b.type = BackgroundType::Ground;
    else
        o.fail("type",
               "is '" + type + "', expected 'environment', 'constant', 'images' or 'ground'");
    const ColorRange fallback =
        b.type == BackgroundType::Ground ? ColorRange{{0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}} : b.color;
    b.color = color_range(o, "color", fallback);
    b.images_folder = resolve_folder(o.string("folder", ""), source);
    if (b.type == BackgroundType::Images && b.images_folder.empty())
        o.fail("folder", "is required for background type 'images'");
    if (b.type != BackgroundType::Images && !b.images_folder.empty())
        o.fail("folder", "is only used by background type 'images'");
    return b;
}

const char* light_type_name(LightType t) {
    return t == LightType::Rect ? "rect" : "point";
}

const char* background_type_name(BackgroundType t) {
    switch (t) {
        case BackgroundType::Environment:
            return "environment";
        case BackgroundType::Constant:
            return "constant";
        case BackgroundType::Images:
            return "images";
        case BackgroundType::Ground:
            return "ground";
    }
    return "?";
}

Json to_json(const Range& r) {
    return Json::array({r.lo, r.hi});
}

Json to_json(const std::array<double, 3>& a) {
    return Json::array({a[0], a[1], a[2]});
}

}  // namespace

SingleRecipe parse_single_recipe(const Json& json, const std::string& source) {
    JsonReader o(json, source, UnknownKeys::Error, "",
                 "see scenes/README.md for the recipe's keys");
    o.expect_object();
    SingleRecipe r;
    r.source = source;
    o.string("comment", "");  // free text, for the recipe's reader
    r.split = o.string("split", r.split);
    if (r.split.empty() || r.split.find('/') != std::string::npos || r.split[0] == '.')
        o.fail("split", "must be a plain folder name");
    r.views = o.integer("views", r.views);
    require(r.views >= 1, o, "views", "must be at least 1");
    r.views_per_scene = o.integer("views_per_scene", r.views_per_scene);
    require(r.views_per_scene >= 1 && r.views_per_scene <= 1000000, o, "views_per_scene",
            "must be in [1, 1000000]");
    r.camera = parse_camera(o.child("camera"));
    const std::array<double, 3> up = triple(o, "up", {0, 1, 0});
    r.up = Vec3(up[0], up[1], up[2]);
    require(r.up.norm() > 0 && r.up.allFinite(), o, "up", "must not be zero");
    r.distance = range(o, "distance", r.distance);
    require_positive(r.distance, o, "distance");
    r.elevation_deg = range(o, "elevation_deg", r.elevation_deg);
    require_elevation(r.elevation_deg, o, "elevation_deg");
    r.roll_deg = range(o, "roll_deg", r.roll_deg);
    require(r.roll_deg.lo >= -180 && r.roll_deg.hi <= 180, o, "roll_deg",
            "must lie within [-180, 180] degrees");
    r.lights = parse_lights(o.child("lights"));
    r.environment = parse_environment(o.child("environment"), source);
    r.background = parse_background(o.child("background"), source);
    if (r.background.type == BackgroundType::Ground && r.elevation_deg.lo < 0)
        o.fail("elevation_deg",
               "must be at least 0 with a ground plane (a camera below it sees its underside)");
    r.spp = o.integer("spp", r.spp);
    require(r.spp >= 1 && r.spp <= 65536, o, "spp", "must be in [1, 65536]");
    r.max_depth = o.integer("max_depth", r.max_depth);
    require(r.max_depth >= 1 && r.max_depth <= 64, o, "max_depth", "must be in [1, 64]");
    r.clamp_indirect = o.number("clamp_indirect", r.clamp_indirect);
    require(r.clamp_indirect >= 0, o, "clamp_indirect", "must not be negative (0 = off)");
    r.depth_scale = o.number("depth_scale", r.depth_scale);
    require(r.depth_scale > 0, o, "depth_scale", "must be positive");
    r.rgb = o.string("rgb", r.rgb);
    require(r.rgb == "jpg" || r.rgb == "png", o, "rgb", "must be 'jpg' or 'png'");
    r.seed = o.unsigned_integer("seed", r.seed);
    o.finish();
    return r;
}

SingleRecipe read_single_recipe(const std::string& path) {
    return parse_single_recipe(read_json(path), path);
}

Json to_json(const SingleRecipe& r) {
    Json camera = Json::object();
    Json K = Json::array();
    for (int i = 0; i < 9; ++i) K.push_back(r.camera.K(i / 3, i % 3));
    camera["K"] = K;
    camera["width"] = r.camera.width;
    camera["height"] = r.camera.height;
    const auto color = [](Json& object, const char* key, const ColorRange& c) {
        object[std::string(key) + "_min"] = to_json(c.lo);
        object[std::string(key) + "_max"] = to_json(c.hi);
    };
    Json lights = {{"count", to_json(r.lights.count)},
                   {"type", light_type_name(r.lights.type)},
                   {"distance", to_json(r.lights.distance)},
                   {"elevation_deg", to_json(r.lights.elevation_deg)},
                   {"size", to_json(r.lights.size)},
                   {"power", to_json(r.lights.power)}};
    color(lights, "color", r.lights.color);
    Json environment = {{"radiance", to_json(r.environment.radiance)},
                        {"maps", r.environment.maps_folder},
                        {"map_strength", to_json(r.environment.map_strength)}};
    Json background = {{"type", background_type_name(r.background.type)},
                       {"folder", r.background.images_folder}};
    color(background, "color", r.background.color);
    return Json{{"split", r.split},
                {"views", r.views},
                {"views_per_scene", r.views_per_scene},
                {"camera", camera},
                {"up", Json::array({r.up.x(), r.up.y(), r.up.z()})},
                {"distance", to_json(r.distance)},
                {"elevation_deg", to_json(r.elevation_deg)},
                {"roll_deg", to_json(r.roll_deg)},
                {"lights", lights},
                {"environment", environment},
                {"background", background},
                {"spp", r.spp},
                {"max_depth", r.max_depth},
                {"clamp_indirect", r.clamp_indirect},
                {"depth_scale", r.depth_scale},
                {"rgb", r.rgb},
                {"seed", r.seed}};
}

}  // namespace ov9d
