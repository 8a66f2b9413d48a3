#include "ov9d/generate/scene_physics.h"

#include "ov9d/core/error.h"
#include "ov9d/physics/placement.h"
#include "ov9d/physics/settle.h"

namespace ov9d {

namespace {

PhysicsSettings physics_settings(const PhysicsRecipe& r) {
    PhysicsSettings s;
    s.margin_mm = r.collision_margin_mm;
    s.friction = r.friction;
    s.linear_damping = r.linear_damping;
    s.angular_damping = r.angular_damping;
    s.substeps = r.substeps_per_frame;
    s.frame_s = 1.0 / r.frame_rate_hz;
    s.solver_iterations = r.solver_iterations;
    s.min_s = r.min_time_s;
    s.max_s = r.max_time_s;
    s.check_every_s = r.check_interval_s;
    s.rest_speed_mm_s = r.rest_speed_mm_s;
    s.rest_angular_rad_s = r.rest_angular_speed_rad_s;
    return s;
}

}  // namespace

SceneSettling settle_scene(const MultiRecipe& recipe, std::uint64_t seed, int scene_index,
                           const MultiScene& draw,
                           const std::vector<const LoadedObject*>& slot_objects) {
    const int targets = int(draw.objects.size());
    std::vector<PhysicsBody> bodies;
    std::vector<int> slot_of_body;
    for (int slot = 0; slot < int(slot_objects.size()); ++slot) {
        if (!slot_objects[size_t(slot)]) continue;
        PhysicsBody body;
        body.name = slot_objects[size_t(slot)]->model.info.name;
        body.mesh = &slot_objects[size_t(slot)]->model.mesh;
        body.mass_kg = recipe.physics.mass_kg;
        bodies.push_back(body);
        slot_of_body.push_back(slot);
    }
    Room room;
    room.floor_half_extent_mm = recipe.room.half_size_mm();
    room.wall_height_mm = recipe.room.wall_height_mm;
    const PhysicsSettings settings = physics_settings(recipe.physics);
    std::vector<RigidTransform> start;
    try {
        start = place_without_overlap(
            bodies, room,
            [&](int body, int attempt) {
                return sample_initial_pose(recipe, seed, scene_index, slot_of_body[size_t(body)],
                                           attempt);
            },
            recipe.placement.max_attempts, settings);
    } catch (const Error& e) {
        throw Error(e.file(), "scene " + std::to_string(scene_index) + ": " + e.reason());
    }
    for (size_t b = 0; b < bodies.size(); ++b) bodies[b].world_from_model = start[b];
    const SettleResult settled = settle(bodies, room, settings);

    SceneSettling out;
    out.exploded = settled.exploded;
    out.at_rest = settled.at_rest;
    out.simulated_s = settled.simulated_s;
    out.skipped = settled.skipped;
    for (size_t b = 0; b < bodies.size(); ++b) {
        const int slot = slot_of_body[b];
        const LoadedObject* object = slot_objects[size_t(slot)];
        if (!settled.in_room[b]) {
            // Skipped bodies are not in the room either; they are named in `skipped`.
            bool skipped = false;
            for (const std::string& s : settled.skipped) skipped |= s.rfind(bodies[b].name, 0) == 0;
            if (!skipped) out.left_room.push_back(object->model.info.name);
            continue;
        }
        out.objects.push_back({object,
                               scene_materials(object->model.mesh, draw.materials[size_t(slot)]),
                               settled.world_from_model[b], slot < targets});
    }
    return out;
}

}  // namespace ov9d
