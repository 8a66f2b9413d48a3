#include "ov9d/physics/settle.h"

#include <algorithm>
#include <cmath>

#include "ov9d/physics/body_checks.h"
#include "ov9d/physics/physics_world.h"

namespace ov9d {
namespace {

// Faster than this is an explosion: a drop from the top of a 2 m wall reaches about 6 m/s.
constexpr double kAbsurdSpeed_mm_s = 100e3;
// Further from the room's centre than this many room sizes, a body has been flung away.
constexpr double kFarOutRooms = 10;

bool exploded(const BodyState& s, const Room& room) {
    const double far = kFarOutRooms * std::max(room.floor_half_extent_mm, room.wall_height_mm);
    if (!is_finite(s.world_from_model) || !s.velocity_mm_s.allFinite() ||
        !s.angular_velocity_rad_s.allFinite())
        return true;
    return s.velocity_mm_s.norm() > kAbsurdSpeed_mm_s ||
           s.world_from_model.t.cwiseAbs().maxCoeff() > far;
}

bool inside(const Room& room, const Vec3& p) {
    const double h = room.floor_half_extent_mm;
    return std::abs(p.x()) <= h && std::abs(p.y()) <= h && p.z() >= 0 &&
           p.z() <= room.wall_height_mm;
}

// At rest now (Bullet's velocities) and on average since the last check (the poses), so that
// neither a body caught at the top of a rock nor one creeping steadily counts as resting.
bool at_rest(const BodyState& now, const RigidTransform& before, double interval_s,
             const PhysicsSettings& s) {
    const double mean_speed = (now.world_from_model.t - before.t).norm() / interval_s;
    const double mean_turn =
        rotation_angle(now.world_from_model.R * before.R.transpose()) / interval_s;
    return now.velocity_mm_s.norm() < s.rest_speed_mm_s &&
           now.angular_velocity_rad_s.norm() < s.rest_angular_rad_s &&
           mean_speed < s.rest_speed_mm_s && mean_turn < s.rest_angular_rad_s;
}

std::vector<RigidTransform> poses(const PhysicsWorld& world) {
    std::vector<RigidTransform> out;
    for (int b = 0; b < world.body_count(); ++b) out.push_back(world.state(b).world_from_model);
    return out;
}

int frames_in(double seconds, double frame_s) {
    return std::max(1, int(std::ceil(seconds / frame_s - 1e-9)));
}

// Steps frame by frame until every body rests at a check from min_s on, something explodes,
// or max_s runs out; fills simulated_s, at_rest and exploded.
void run(PhysicsWorld& world, const Room& room, const PhysicsSettings& s, SettleResult* result) {
    const double dt = s.frame_s / s.substeps;
    const int per_check = frames_in(s.check_every_s, s.frame_s);
    const int min_frames = frames_in(s.min_s, s.frame_s);
    const int max_frames = std::max(min_frames, frames_in(s.max_s, s.frame_s));
    std::vector<RigidTransform> at_last_check = poses(world);
    int frame = 0;
    while (frame < max_frames && !result->at_rest && !result->exploded) {
        ++frame;
        for (int k = 0; k < s.substeps; ++k) world.step(dt);
        bool resting = frame >= min_frames && frame % per_check == 0;
        for (int b = 0; b < world.body_count(); ++b) {
            const BodyState state = world.state(b);
            if (exploded(state, room)) result->exploded = true;
            resting = resting && at_rest(state, at_last_check[b], per_check * s.frame_s, s);
        }
        result->at_rest = resting && !result->exploded;
        if (frame % per_check == 0) at_last_check = poses(world);
    }
    result->simulated_s = frame * s.frame_s;
}

}  // namespace

std::string body_name(const PhysicsBody& body, int index) {
    if (!body.name.empty()) return body.name;
    if (body.mesh && !body.mesh->source.empty()) return body.mesh->source;
    return "body " + std::to_string(index);
}

SettleResult settle(const std::vector<PhysicsBody>& bodies, const Room& room,
                    const PhysicsSettings& settings) {
    check_physics_settings(settings, room);
    for (int i = 0; i < int(bodies.size()); ++i) check_body(bodies[i], body_name(bodies[i], i));

    const int n = int(bodies.size());
    SettleResult result;
    result.in_room.assign(n, false);
    result.speed_mm_s.assign(n, 0);
    result.angular_speed_rad_s.assign(n, 0);
    for (const PhysicsBody& body : bodies) result.world_from_model.push_back(body.world_from_model);

    PhysicsWorld world(settings);
    world.add_room(room);
    std::vector<int> simulated;  // the body index of each world body
    for (int i = 0; i < n; ++i) {
        std::string why_not;
        const auto hull = collision_hull(*bodies[i].mesh, settings.margin_mm, &why_not);
        if (!hull) {
            result.skipped.push_back(body_name(bodies[i], i) + ": " + why_not);
            continue;
        }
        world.add_body(*hull, bodies[i].mass_kg, bodies[i].world_from_model,
                       bodies[i].velocity_mm_s);
        simulated.push_back(i);
    }
    run(world, room, settings, &result);
    for (int b = 0; b < int(simulated.size()); ++b) {
        const BodyState state = world.state(b);
        const int i = simulated[b];
        result.world_from_model[i] = state.world_from_model;
        result.in_room[i] = inside(room, state.world_from_model.t);
        result.speed_mm_s[i] = state.velocity_mm_s.norm();
        result.angular_speed_rad_s[i] = state.angular_velocity_rad_s.norm();
    }
    return result;
}

}  // namespace ov9d
