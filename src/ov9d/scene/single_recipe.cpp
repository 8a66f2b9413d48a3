#include "ov9d/scene/single_recipe.h"

#include "ov9d/core/error.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

namespace {

void require(bool ok, JsonReader& o, const char* key, const char* what) {
    if (!ok) o.fail(key, what);
}

void require_elevation(const Range& r, JsonReader& o, const char* key) {
    require_within(r, -90, 90, o, key, "degrees");
}

LightsRecipe parse_lights(JsonReader o) {
    LightsRecipe l;
    l.count = read_integer_range(o, "count", l.count, 0, 64);
    const std::string type = o.string("type", "rect");
    if (type == "rect")
        l.type = LightType::Rect;
    else if (type == "point")
        l.type = LightType::Point;
    else
        o.fail("type", "is '" + type + "', expected 'rect' or 'point'");
    l.distance = read_range(o, "distance", l.distance);
    require_positive(l.distance, o, "distance");
    l.elevation_deg = read_range(o, "elevation_deg", l.elevation_deg);
    require_elevation(l.elevation_deg, o, "elevation_deg");
    l.size = read_range(o, "size", l.size);
    require_positive(l.size, o, "size");
    l.power = read_range(o, "power", l.power);
    require_non_negative(l.power, o, "power");
    l.color = read_color_range(o, "color", l.color);
    return l;
}

EnvironmentRecipe parse_environment(JsonReader o, const std::string& source) {
    EnvironmentRecipe e;
    e.radiance = read_range(o, "radiance", e.radiance);
    require_non_negative(e.radiance, o, "radiance");
    e.maps_folder = resolve_recipe_folder(o.string("maps", ""), source);
    e.map_strength = read_range(o, "map_strength", e.map_strength);
    require_non_negative(e.map_strength, o, "map_strength");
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
    b.color = read_color_range(o, "color", fallback);
    b.images_folder = resolve_recipe_folder(o.string("folder", ""), source);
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

}  // namespace

SingleRecipe parse_single_recipe(const Json& json, const std::string& source) {
    JsonReader o(json, source, UnknownKeys::Error, "",
                 "see scenes/README.md for the recipe's keys");
    o.expect_object();
    SingleRecipe r;
    r.source = source;
    o.string("comment", "");  // free text, for the recipe's reader
    r.split = read_split(o, r.split);
    r.views = o.integer("views", r.views);
    require(r.views >= 1, o, "views", "must be at least 1");
    r.views_per_scene = o.integer("views_per_scene", r.views_per_scene);
    require(r.views_per_scene >= 1 && r.views_per_scene <= 1000000, o, "views_per_scene",
            "must be in [1, 1000000]");
    r.camera = read_camera(o.child("camera"));
    const std::array<double, 3> up = read_triple(o, "up", {0, 1, 0});
    r.up = Vec3(up[0], up[1], up[2]);
    require(r.up.norm() > 0 && r.up.allFinite(), o, "up", "must not be zero");
    r.distance = read_range(o, "distance", r.distance);
    require_positive(r.distance, o, "distance");
    r.elevation_deg = read_range(o, "elevation_deg", r.elevation_deg);
    require_elevation(r.elevation_deg, o, "elevation_deg");
    r.roll_deg = read_range(o, "roll_deg", r.roll_deg);
    require_within(r.roll_deg, -180, 180, o, "roll_deg", "degrees");
    r.lights = parse_lights(o.child("lights"));
    r.environment = parse_environment(o.child("environment"), source);
    r.background = parse_background(o.child("background"), source);
    if (r.background.type == BackgroundType::Ground && r.elevation_deg.lo < 0)
        o.fail("elevation_deg",
               "must be at least 0 with a ground plane (a camera below it sees its underside)");
    read_render_settings(o, &r);
    o.finish();
    return r;
}

SingleRecipe read_single_recipe(const std::string& path) {
    return parse_single_recipe(read_json(path), path);
}

Json to_json(const SingleRecipe& r) {
    Json lights = {{"count", to_json(r.lights.count)},
                   {"type", light_type_name(r.lights.type)},
                   {"distance", to_json(r.lights.distance)},
                   {"elevation_deg", to_json(r.lights.elevation_deg)},
                   {"size", to_json(r.lights.size)},
                   {"power", to_json(r.lights.power)}};
    add_color_json(lights, "color", r.lights.color);
    Json environment = {{"radiance", to_json(r.environment.radiance)},
                        {"maps", r.environment.maps_folder},
                        {"map_strength", to_json(r.environment.map_strength)}};
    Json background = {{"type", background_type_name(r.background.type)},
                       {"folder", r.background.images_folder}};
    add_color_json(background, "color", r.background.color);
    Json out{{"split", r.split},
             {"views", r.views},
             {"views_per_scene", r.views_per_scene},
             {"camera", camera_json(r.camera)},
             {"up", Json::array({r.up.x(), r.up.y(), r.up.z()})},
             {"distance", to_json(r.distance)},
             {"elevation_deg", to_json(r.elevation_deg)},
             {"roll_deg", to_json(r.roll_deg)},
             {"lights", lights},
             {"environment", environment},
             {"background", background}};
    add_render_settings_json(r, out);
    return out;
}

}  // namespace ov9d
