#include "ov9d/scene/multi_recipe.h"

#include <cstdint>

#include "ov9d/core/error.h"
#include "ov9d/io/json_fields.h"

namespace ov9d {

namespace {

constexpr const char* kAxes[] = {"x", "y", "z"};

constexpr ShellCenter kCenters[] = {ShellCenter::Origin, ShellCenter::Poi};
constexpr const char* kCenterNames[] = {"origin", "poi"};
constexpr PoiChoice kPois[] = {PoiChoice::Central, PoiChoice::Random};
constexpr const char* kPoiNames[] = {"central", "random"};

double positive(JsonReader& o, const char* key, double fallback) {
    const double v = o.number(key, fallback);
    if (!(v > 0)) o.fail(key, "must be positive");
    return v;
}

int integer_in(JsonReader& o, const char* key, int fallback, int lo, int hi) {
    const int v = o.integer(key, fallback);
    if (v < lo || v > hi)
        o.fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
}

DistractorsRecipe read_distractors(JsonReader o, const std::string& source) {
    DistractorsRecipe d;
    d.objects = resolve_recipe_folder(o.string("objects", ""), source);
    d.count = read_integer_range(o, "count", d.count, 0, 1000);
    if (d.count.hi > 0 && d.objects.empty()) o.fail("count", "needs distractors.objects");
    if (d.count.hi == 0 && !d.objects.empty())
        o.fail("objects", "is unused while distractors.count is 0");
    return d;
}

MaterialsRecipe read_materials(JsonReader o) {
    MaterialsRecipe m;
    m.roughness = read_range(o, "roughness", m.roughness);
    require_within(m.roughness, 0, 1, o, "roughness", "");
    m.specular = read_range(o, "specular", m.specular);
    require_within(m.specular, 0, 1, o, "specular", "");
    return m;
}

// Three ranges, one per axis.
std::array<Range, 3> read_axes(JsonReader& o, const char* key,
                               const std::array<Range, 3>& fallback) {
    const Json* v = o.get(key);
    if (!v) return fallback;
    if (!v->is_array() || v->size() != 3)
        o.fail(key, "is " + describe_json_type(*v) + ", expected 3 ranges (x, y, z)");
    std::array<Range, 3> out;
    for (size_t i = 0; i < 3; ++i)
        out[i] = as_range(o, (*v)[i], std::string(key) + "[" + std::to_string(i) + "]");
    return out;
}

PlacementRecipe read_placement(JsonReader o, const RoomRecipe& room) {
    PlacementRecipe p;
    p.min_mm = read_axes(o, "min_mm", p.min_mm);
    p.max_mm = read_axes(o, "max_mm", p.max_mm);
    for (int i = 0; i < 3; ++i) {
        if (p.min_mm[size_t(i)].hi > p.max_mm[size_t(i)].lo)
            o.fail("min_mm", std::string("reaches above max_mm along ") + kAxes[i] +
                                 " (the box could turn inside out)");
    }
    const double half = room.half_size_mm();
    for (int i = 0; i < 2; ++i) {
        const std::string outside =
            std::string("reaches outside the room's floor along ") + kAxes[i];
        if (p.min_mm[size_t(i)].lo < -half) o.fail("min_mm", outside);
        if (p.max_mm[size_t(i)].hi > half) o.fail("max_mm", outside);
    }
    if (p.min_mm[2].lo < 0) o.fail("min_mm", "reaches below the floor (z < 0)");
    if (p.max_mm[2].hi > room.wall_height_mm)
        o.fail("max_mm", "reaches above the walls (room.wall_height_mm)");
    p.max_attempts = integer_in(o, "max_attempts", p.max_attempts, 1, 1000000);
    return p;
}

Json placement_json(const PlacementRecipe& p) {
    const auto axes = [](const std::array<Range, 3>& a) {
        return Json::array({to_json(a[0]), to_json(a[1]), to_json(a[2])});
    };
    return Json{
        {"min_mm", axes(p.min_mm)}, {"max_mm", axes(p.max_mm)}, {"max_attempts", p.max_attempts}};
}

SceneLightsRecipe read_lights(JsonReader o) {
    SceneLightsRecipe l;
    JsonReader c = o.child("ceiling");
    l.ceiling.size_mm = positive(c, "size_mm", l.ceiling.size_mm);
    l.ceiling.height_mm = positive(c, "height_mm", l.ceiling.height_mm);
    l.ceiling.strength = read_range(c, "strength", l.ceiling.strength);
    require_non_negative(l.ceiling.strength, c, "strength");
    l.ceiling.color = read_color_range(c, "color", l.ceiling.color);
    JsonReader p = o.child("point");
    l.point.power_w = p.number("power_w", l.point.power_w);
    if (!(l.point.power_w >= 0)) p.fail("power_w", "must not be negative");
    l.point.shell = read_shell(p, l.point.shell);
    l.point.color = read_color_range(p, "color", l.point.color);
    return l;
}

Json lights_json(const SceneLightsRecipe& l) {
    Json ceiling{{"size_mm", l.ceiling.size_mm},
                 {"height_mm", l.ceiling.height_mm},
                 {"strength", to_json(l.ceiling.strength)}};
    add_color_json(ceiling, "color", l.ceiling.color);
    Json point{{"power_w", l.point.power_w}};
    add_shell_json(l.point.shell, point);
    add_color_json(point, "color", l.point.color);
    return Json{{"ceiling", ceiling}, {"point", point}};
}

CapturesRecipe read_captures(JsonReader o, const ObjectsRecipe& objects) {
    CapturesRecipe c;
    c.count = integer_in(o, "count", c.count, 1, 100000);
    c.center = read_choice(o, "center", c.center, kCenters, kCenterNames);
    c.poi = read_choice(o, "poi", c.poi, kPois, kPoiNames);
    c.poi_subset = integer_in(o, "poi_subset", c.poi_subset, 1, 1000000);
    c.shell = read_shell(o, c.shell);
    c.roll_deg = read_range(o, "roll_deg", c.roll_deg);
    require_within(c.roll_deg, -180, 180, o, "roll_deg", "degrees");
    c.min_obstacle_distance_mm = o.number("min_obstacle_distance_mm", c.min_obstacle_distance_mm);
    if (!(c.min_obstacle_distance_mm >= 0))
        o.fail("min_obstacle_distance_mm", "must not be negative");
    c.min_visible_objects = o.integer("min_visible_objects", c.min_visible_objects);
    if (c.min_visible_objects < 0 || c.min_visible_objects > objects.count.lo)
        o.fail("min_visible_objects", "must be in [0, objects.count's lower end]");
    c.min_visible_fraction = o.number("min_visible_fraction", c.min_visible_fraction);
    if (!(c.min_visible_fraction >= 0 && c.min_visible_fraction <= 1))
        o.fail("min_visible_fraction", "must lie within [0, 1]");
    c.max_attempts = integer_in(o, "max_attempts", c.max_attempts, 1, 1000000);
    return c;
}

Json captures_json(const CapturesRecipe& c) {
    Json out{{"count", c.count},
             {"center", c.center == ShellCenter::Origin ? "origin" : "poi"},
             {"poi", c.poi == PoiChoice::Central ? "central" : "random"},
             {"poi_subset", c.poi_subset},
             {"roll_deg", to_json(c.roll_deg)},
             {"min_obstacle_distance_mm", c.min_obstacle_distance_mm},
             {"min_visible_objects", c.min_visible_objects},
             {"min_visible_fraction", c.min_visible_fraction},
             {"max_attempts", c.max_attempts}};
    add_shell_json(c.shell, out);
    return out;
}

// scenes, images_per_folder and their agreement with captures.count.
void read_scene_counts(JsonReader& o, MultiRecipe& r) {
    r.scenes = integer_in(o, "scenes", r.scenes, 1, 10000000);
    r.images_per_folder = integer_in(o, "images_per_folder", r.images_per_folder, 1, 1000000);
    if (r.images_per_folder % r.captures.count != 0)
        o.fail("images_per_folder", "must be a multiple of captures.count (" +
                                        std::to_string(r.captures.count) +
                                        "), so that a folder holds whole scenes");
    if (std::int64_t(r.scenes) * r.captures.count > 2147483647)
        o.fail("scenes", "times captures.count must fit 2^31 − 1 images");
}

}  // namespace

MultiRecipe parse_multi_recipe(const Json& json, const std::string& source) {
    JsonReader o(json, source, UnknownKeys::Error, "",
                 "see scenes/README.md for the recipe's keys");
    o.expect_object();
    MultiRecipe r;
    r.source = source;
    o.string("comment", "");  // free text, for the recipe's reader
    r.split = read_split(o, r.split);
    r.camera = read_camera(o.child("camera"));
    JsonReader objects = o.child("objects");
    r.objects.count = read_integer_range(objects, "count", r.objects.count, 1, 1000);
    r.distractors = read_distractors(o.child("distractors"), source);
    r.materials = read_materials(o.child("materials"));
    r.room = read_room_recipe(o.child("room"), source);
    r.placement = read_placement(o.child("placement"), r.room);
    r.physics = read_physics_recipe(o.child("physics"));
    r.lights = read_lights(o.child("lights"));
    r.captures = read_captures(o.child("captures"), r.objects);
    read_scene_counts(o, r);
    read_render_settings(o, &r);
    o.finish();
    return r;
}

MultiRecipe read_multi_recipe(const std::string& path) {
    return parse_multi_recipe(read_json(path), path);
}

Json to_json(const MultiRecipe& r) {
    Json out{{"split", r.split},
             {"scenes", r.scenes},
             {"images_per_folder", r.images_per_folder},
             {"camera", camera_json(r.camera)},
             {"objects", Json{{"count", to_json(r.objects.count)}}},
             {"distractors",
              Json{{"objects", r.distractors.objects}, {"count", to_json(r.distractors.count)}}},
             {"materials", Json{{"roughness", to_json(r.materials.roughness)},
                                {"specular", to_json(r.materials.specular)}}},
             {"placement", placement_json(r.placement)},
             {"physics", to_json(r.physics)},
             {"room", to_json(r.room)},
             {"lights", lights_json(r.lights)},
             {"captures", captures_json(r.captures)}};
    add_render_settings_json(r, out);
    return out;
}

ImageSlot image_slot(const MultiRecipe& recipe, int scene_index, int capture) {
    if (scene_index < 0 || scene_index >= recipe.scenes || capture < 0 ||
        capture >= recipe.captures.count)
        throw Error(recipe.source, "scene " + std::to_string(scene_index) + ", capture " +
                                       std::to_string(capture) + " is outside the recipe's " +
                                       std::to_string(recipe.scenes) + " scenes of " +
                                       std::to_string(recipe.captures.count) + " captures");
    const std::int64_t image = std::int64_t(scene_index) * recipe.captures.count + capture;
    return {int(image / recipe.images_per_folder), int(image % recipe.images_per_folder)};
}

}  // namespace ov9d
