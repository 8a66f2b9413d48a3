// Settling: objects dropped into a room fall, collide and come to rest (Bullet, behind this
// Bullet-free interface). Lengths in millimetres, as everywhere in the data model; frames as in
// docs/conventions.md (floor at z = 0, +z up).
#pragma once

#include <string>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"

namespace ov9d {

// One object, in its model frame (mm, origin at the bounding-box centre).
struct PhysicsBody {
    std::string name;  // for messages and SettleResult::skipped; the mesh's source when empty
    const Mesh* mesh = nullptr;  // its vertices make the collision shape (a convex hull)
    double mass_kg = 1.0;
    RigidTransform world_from_model;    // where it starts
    Vec3 velocity_mm_s = Vec3::Zero();  // its start velocity (a throw); at rest by default
};

// The floor is z = 0 (infinite, so whatever leaves the room still lands and rests); walls stand
// at x = ±half extent and y = ±half extent, wall_height_mm tall.
struct Room {
    double floor_half_extent_mm = 2000;
    double wall_height_mm = 2000;
};

// BlenderProc's values for the BOP challenge scenes.
struct PhysicsSettings {
    // Around each hull, as Bullet (and Blender) add it: bodies rest this far above what they
    // stand on, and never cut into it. (Shrinking the hull by it first would rest them on the
    // surface but round sharp corners inwards by several millimetres.)
    double margin_mm = 1;
    double friction = 100;  // Bullet caps the product of two frictions at 10
    double linear_damping = 0.99, angular_damping = 0.99;
    int substeps = 20;  // per frame
    double frame_s = 1.0 / 24;
    int solver_iterations = 25;
    double min_s = 3, max_s = 10, check_every_s = 1;
    // At rest: every body's speed, now and on average since the last check, below both.
    double rest_speed_mm_s = 10, rest_angular_rad_s = 0.1;
};

struct SettleResult {
    std::vector<RigidTransform> world_from_model;  // per body, after settling
    std::vector<bool> in_room;       // false: it left the room, or was skipped (not in the scene)
    std::vector<double> speed_mm_s;  // per body at the end (0 for skipped ones)
    std::vector<double> angular_speed_rad_s;
    double simulated_s = 0;
    bool at_rest = false;   // every body was at rest at a check; false: max_s ran out
    bool exploded = false;  // NaN, an absurd speed or a body far out of the room: retry the
                            // scene with another seed (the poses are then meaningless)
    std::vector<std::string> skipped;  // bodies whose mesh spans no area (named, with why);
                                       // they keep their start pose and take no part
};

// Simulates until every body is at rest (checked every check_every_s from min_s on) or max_s.
// Deterministic: the same bodies in the same order give the same poses, bit for bit.
// A null mesh, a non-positive mass or a non-finite value in a body or its mesh throws
// ov9d::Error naming the body. Each call builds its own Bullet world, on the calling thread, so
// calls on several threads at once are independent (Bullet's process-wide state is settings left
// at their defaults, unset callbacks and statistics counters).
SettleResult settle(const std::vector<PhysicsBody>& bodies, const Room& room,
                    const PhysicsSettings& settings);

// The name a body goes by in messages: its own, else its mesh's source, else "body <index>".
std::string body_name(const PhysicsBody& body, int index);

}  // namespace ov9d
