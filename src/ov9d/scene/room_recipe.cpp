#include "ov9d/scene/room_recipe.h"

#include <algorithm>
#include <cmath>

#include "ov9d/io/json_fields.h"

namespace ov9d {

namespace {

constexpr ProceduralKind kKinds[] = {ProceduralKind::Checker, ProceduralKind::Noise,
                                     ProceduralKind::Tiles, ProceduralKind::Wood};

std::vector<ProceduralKind> read_kinds(JsonReader& o, const std::vector<ProceduralKind>& fallback) {
    const Json* v = o.get("kinds");
    if (!v) return fallback;
    if (!v->is_array() || v->empty())
        o.fail("kinds", "is " + describe_json_type(*v) + ", expected a non-empty array of names");
    std::vector<ProceduralKind> kinds;
    for (const Json& name : *v) {
        const auto known = std::find_if(std::begin(kKinds), std::end(kKinds), [&](auto k) {
            return name.is_string() && name.get<std::string>() == procedural_kind_name(k);
        });
        if (known == std::end(kKinds))
            o.fail("kinds", "has " +
                                (name.is_string() ? "'" + name.get<std::string>() + "'"
                                                  : describe_json_type(name)) +
                                ", expected 'checker', 'noise', 'tiles' or 'wood'");
        if (std::find(kinds.begin(), kinds.end(), *known) != kinds.end())
            o.fail("kinds", "names '" + std::string(procedural_kind_name(*known)) + "' twice");
        kinds.push_back(*known);
    }
    return kinds;
}

ProceduralRecipe read_procedural(JsonReader o) {
    ProceduralRecipe p;
    p.kinds = read_kinds(o, p.kinds);
    p.size_px = o.integer("size_px", p.size_px);
    if (p.size_px < 16 || p.size_px > 4096) o.fail("size_px", "must be in [16, 4096]");
    p.color = read_color_range(o, "color", p.color);
    p.checker_squares = read_integer_range(o, "checker_squares", p.checker_squares, 2, 256);
    if (std::fmod(p.checker_squares.lo, 2) != 0 || std::fmod(p.checker_squares.hi, 2) != 0)
        o.fail("checker_squares", "must be even (the pattern repeats seamlessly)");
    p.noise_cells = read_integer_range(o, "noise_cells", p.noise_cells, 1, 256);
    p.tile_count = read_integer_range(o, "tile_count", p.tile_count, 1, 256);
    p.grout_fraction = read_range(o, "grout_fraction", p.grout_fraction);
    require_within(p.grout_fraction, 0, 0.5, o, "grout_fraction", "");
    p.wood_rings = read_integer_range(o, "wood_rings", p.wood_rings, 1, 1024);
    p.wood_turbulence = read_range(o, "wood_turbulence", p.wood_turbulence);
    require_non_negative(p.wood_turbulence, o, "wood_turbulence");
    if (p.checker_squares.hi > p.size_px || p.tile_count.hi > p.size_px)
        o.fail("size_px", "must be at least checker_squares and tile_count");
    return p;
}

double positive(JsonReader& o, const char* key, double fallback) {
    const double v = o.number(key, fallback);
    if (!(v > 0)) o.fail(key, "must be positive");
    return v;
}

}  // namespace

const char* procedural_kind_name(ProceduralKind kind) {
    switch (kind) {
        case ProceduralKind::Checker:
            return "checker";
        case ProceduralKind::Noise:
            return "noise";
        case ProceduralKind::Tiles:
            return "tiles";
        case ProceduralKind::Wood:
            return "wood";
    }
    return "?";
}

RoomRecipe read_room_recipe(JsonReader o, const std::string& source) {
    RoomRecipe r;
    r.floor_size_mm = positive(o, "floor_size_mm", r.floor_size_mm);
    r.wall_height_mm = positive(o, "wall_height_mm", r.wall_height_mm);
    r.texture_tile_mm = positive(o, "texture_tile_mm", r.texture_tile_mm);
    r.textures_folder = resolve_recipe_folder(o.string("textures", ""), source);
    r.procedural = read_procedural(o.child("procedural"));
    return r;
}

Json to_json(const RoomRecipe& r) {
    const ProceduralRecipe& p = r.procedural;
    Json kinds = Json::array();
    for (ProceduralKind k : p.kinds) kinds.push_back(procedural_kind_name(k));
    Json procedural{{"kinds", kinds},
                    {"size_px", p.size_px},
                    {"checker_squares", to_json(p.checker_squares)},
                    {"noise_cells", to_json(p.noise_cells)},
                    {"tile_count", to_json(p.tile_count)},
                    {"grout_fraction", to_json(p.grout_fraction)},
                    {"wood_rings", to_json(p.wood_rings)},
                    {"wood_turbulence", to_json(p.wood_turbulence)}};
    add_color_json(procedural, "color", p.color);
    return Json{{"floor_size_mm", r.floor_size_mm},
                {"wall_height_mm", r.wall_height_mm},
                {"texture_tile_mm", r.texture_tile_mm},
                {"textures", r.textures_folder},
                {"procedural", procedural}};
}

}  // namespace ov9d
