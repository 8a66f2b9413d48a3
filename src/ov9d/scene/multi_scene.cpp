#include "ov9d/scene/multi_scene.h"

#include <cmath>
#include <numeric>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/core/rng.h"
#include "ov9d/scene/look_at.h"
#include "ov9d/scene/sampling.h"

namespace ov9d {

namespace {

constexpr double kDegree = M_PI / 180.0;

// Sub-streams of a purpose whose key has room for them.
constexpr std::uint64_t kTargets = 0, kDistractors = 1;
constexpr std::uint64_t kCeiling = 0, kPoint = 1;

// `count` indices into a set of `set_size`, in rounds of random permutations of the whole set
// (a partial Fisher–Yates shuffle, so the last round costs only what it takes).
std::vector<int> draw_selection(Rng& rng, int count, int set_size) {
    std::vector<int> out;
    out.reserve(size_t(count));
    std::vector<int> round(static_cast<size_t>(set_size));
    while (int(out.size()) < count) {
        std::iota(round.begin(), round.end(), 0);
        const int take = std::min(set_size, count - int(out.size()));
        for (int i = 0; i < take; ++i) {
            const int j = i + int(rng.below(std::uint32_t(set_size - i)));
            std::swap(round[size_t(i)], round[size_t(j)]);
            out.push_back(round[size_t(i)]);
        }
    }
    return out;
}

ProceduralTextureParams draw_procedural(Rng& rng, const ProceduralRecipe& p) {
    ProceduralTextureParams t;
    // Every parameter is drawn whatever the kind, so the stream's use is fixed.
    t.kind = p.kinds[rng.below(std::uint32_t(p.kinds.size()))];
    t.size_px = p.size_px;
    t.color_a = draw(rng, p.color);
    t.color_b = draw(rng, p.color);
    const int checker =
        2 * draw_integer(rng, Range{p.checker_squares.lo / 2, p.checker_squares.hi / 2});
    const int cells = draw_integer(rng, p.noise_cells);
    const int tiles = draw_integer(rng, p.tile_count);
    const int rings = draw_integer(rng, p.wood_rings);
    t.grout_fraction = draw(rng, p.grout_fraction);
    t.turbulence = draw(rng, p.wood_turbulence);
    t.noise_seed = rng.next_u64();
    switch (t.kind) {
        case ProceduralKind::Checker:
            t.period = checker;
            break;
        case ProceduralKind::Noise:
            t.period = cells;
            break;
        case ProceduralKind::Tiles:
            t.period = tiles;
            break;
        case ProceduralKind::Wood:
            t.period = rings;
            break;
    }
    return t;
}

RoomTexture draw_room_texture(const MultiRecipe& recipe, std::uint64_t seed, int scene_index,
                              int room_images) {
    Rng rng(seed, RngPurpose::SceneRoom, std::uint64_t(scene_index));
    RoomTexture out;
    if (recipe.room.textures_folder.empty()) {
        out.procedural = draw_procedural(rng, recipe.room.procedural);
        return out;
    }
    if (room_images < 1)
        throw Error(recipe.source,
                    "room.textures: no images in '" + recipe.room.textures_folder + "'");
    out.image = int(rng.below(std::uint32_t(room_images)));
    return out;
}

void draw_lights(const MultiRecipe& recipe, std::uint64_t seed, int scene_index, MultiScene* out) {
    Rng ceiling(seed, RngPurpose::SceneLights, std::uint64_t(scene_index), kCeiling);
    out->ceiling.strength = draw(ceiling, recipe.lights.ceiling.strength);
    out->ceiling.color = draw(ceiling, recipe.lights.ceiling.color);

    Rng point(seed, RngPurpose::SceneLights, std::uint64_t(scene_index), kPoint);
    const PointLightRecipe& p = recipe.lights.point;
    out->point_light.color = draw(point, p.color);
    out->point_light.position_world = draw_shell_point(point, p.shell).offset_mm();
    // Blender's point lamp of power P radiates P / 4π per steradian; the renderer's intensity is
    // per mm² (it divides by the distance in mm squared).
    constexpr double kMm2PerM2 = 1e6;
    out->point_light.intensity = p.power_w / (4 * M_PI) * kMm2PerM2 * out->point_light.color;
}

// Of a random subset of the points, the one nearest the subset's mean (BlenderProc's
// compute_poi); the first such on a tie.
int central_point(Rng& rng, const std::vector<Vec3>& points, int subset) {
    const std::vector<int> chosen =
        draw_selection(rng, std::min(subset, int(points.size())), int(points.size()));
    Vec3 mean = Vec3::Zero();
    for (int i : chosen) mean += points[size_t(i)];
    mean /= double(chosen.size());
    int best = chosen[0];
    for (int i : chosen)
        if ((points[size_t(i)] - mean).squaredNorm() < (points[size_t(best)] - mean).squaredNorm())
            best = i;
    return best;
}

}  // namespace

MultiScene sample_multi_scene(const MultiRecipe& recipe, int object_count_in_set,
                              int distractor_count_in_set, std::uint64_t seed, int scene_index,
                              int room_images) {
    if (object_count_in_set < 1) throw Error(recipe.source, "the object set is empty");
    MultiScene out;
    out.scene_index = scene_index;

    Rng targets(seed, RngPurpose::SceneObjects, std::uint64_t(scene_index), kTargets);
    const int count = draw_integer(targets, recipe.objects.count);
    out.objects = draw_selection(targets, count, object_count_in_set);
    out.objects_with_replacement = count > object_count_in_set;

    Rng distractors(seed, RngPurpose::SceneObjects, std::uint64_t(scene_index), kDistractors);
    const int distractor_count = draw_integer(distractors, recipe.distractors.count);
    if (distractor_count > 0 && distractor_count_in_set < 1)
        throw Error(recipe.source, "distractors.count draws " + std::to_string(distractor_count) +
                                       " distractors from an empty set");
    out.distractors = draw_selection(distractors, distractor_count, distractor_count_in_set);
    out.distractors_with_replacement = distractor_count > distractor_count_in_set;

    for (int slot = 0; slot < out.slot_count(); ++slot) {
        Rng rng(seed, RngPurpose::SceneMaterials, std::uint64_t(scene_index), std::uint64_t(slot));
        SlotMaterial m;
        m.roughness = draw(rng, recipe.materials.roughness);
        m.specular = draw(rng, recipe.materials.specular);
        out.materials.push_back(m);
    }
    out.room_texture = draw_room_texture(recipe, seed, scene_index, room_images);
    draw_lights(recipe, seed, scene_index, &out);
    return out;
}

RigidTransform sample_initial_pose(const MultiRecipe& recipe, std::uint64_t seed, int scene_index,
                                   int object_slot, int attempt) {
    Rng rng(seed, RngPurpose::Placement, std::uint64_t(scene_index), std::uint64_t(object_slot),
            std::uint64_t(attempt));
    const PlacementRecipe& p = recipe.placement;
    Vec3 box_min, box_max;
    for (int i = 0; i < 3; ++i) box_min[i] = draw(rng, p.min_mm[size_t(i)]);
    for (int i = 0; i < 3; ++i) box_max[i] = draw(rng, p.max_mm[size_t(i)]);
    RigidTransform world_from_model;
    for (int i = 0; i < 3; ++i) world_from_model.t[i] = draw(rng, Range{box_min[i], box_max[i]});
    world_from_model.R = draw_rotation(rng);
    return world_from_model;
}

CaptureDraw sample_capture(const MultiRecipe& recipe, std::uint64_t seed, int scene_index,
                           int capture, int attempt,
                           const std::vector<Vec3>& points_of_interest_world) {
    if (points_of_interest_world.empty())
        throw Error(recipe.source, "scene " + std::to_string(scene_index) +
                                       ": no points of interest for the cameras");
    const CapturesRecipe& c = recipe.captures;
    Rng rng(seed, RngPurpose::Capture, std::uint64_t(scene_index), std::uint64_t(capture),
            std::uint64_t(attempt));
    CaptureDraw out;
    out.capture = capture;
    out.attempt = attempt;
    out.poi_index = c.poi == PoiChoice::Central
                        ? central_point(rng, points_of_interest_world, c.poi_subset)
                        : int(rng.below(std::uint32_t(points_of_interest_world.size())));
    out.poi_world = points_of_interest_world[size_t(out.poi_index)];
    out.shell_center_world = c.center == ShellCenter::Poi ? out.poi_world : Vec3::Zero();
    const ShellPoint shell = draw_shell_point(rng, c.shell);
    out.radius_mm = shell.radius_mm;
    out.elevation_deg = shell.elevation_deg;
    out.azimuth_deg = shell.azimuth_deg;
    out.roll_deg = draw(rng, c.roll_deg);
    out.eye_world = out.shell_center_world + shell.offset_mm();
    const RigidTransform look = cam_from_world_look_at(out.eye_world, out.poi_world, Vec3::UnitZ());
    // Roll about the optical axis keeps the POI on it; the image turns clockwise by roll_deg.
    const Mat3 roll = Eigen::AngleAxisd(out.roll_deg * kDegree, Vec3::UnitZ()).toRotationMatrix();
    out.cam_from_world = RigidTransform{roll * look.R, roll * look.t};
    return out;
}

bool capture_accepted(const CapturesRecipe& captures, double nearest_object_mm,
                      const std::vector<double>& target_visib_fractions) {
    if (!(nearest_object_mm >= captures.min_obstacle_distance_mm)) return false;
    int visible = 0;
    for (double f : target_visib_fractions) visible += f >= captures.min_visible_fraction;
    return visible >= captures.min_visible_objects;
}

}  // namespace ov9d
