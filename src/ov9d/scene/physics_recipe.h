// How the objects of a multi-object scene are dropped and settled (the recipe's `physics` keys,
// scenes/README.md): the rigid-body settings BlenderProc's BOP-challenge scripts give Blender's
// Bullet world, in ov9d's units. Only carried here; the physics stage runs them.
#pragma once

#include "ov9d/io/bop_json.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

struct PhysicsRecipe {
    double collision_margin_mm = 1;  // enable_rigidbody's default collision_margin, 0.001 m
    double friction = 100;           // objects and room alike
    double linear_damping = 0.99;    // fraction of velocity lost per second (Bullet's meaning)
    double angular_damping = 0.99;
    double mass_kg = 1;           // every object, whatever its size
    double gravity_mm_s2 = 9810;  // Blender's scene default, along −z
    double frame_rate_hz = 24;    // Blender's default; a "frame" of the simulation
    int substeps_per_frame = 20;  // so the time step is 1 / (24 · 20) s
    int solver_iterations = 25;
    double min_time_s = 3;        // simulated at least this long,
    double max_time_s = 10;       // at most this long,
    double check_interval_s = 1;  // and checked for rest every this often after min_time_s:
    // at rest when no object moved faster than these over the last second.
    double rest_speed_mm_s = 10;
    double rest_angular_speed_rad_s = 0.1;

    double time_step_s() const { return 1.0 / (frame_rate_hz * substeps_per_frame); }
};

// Reads the `physics` object (every key optional); out-of-range values throw naming the key.
PhysicsRecipe read_physics_recipe(JsonReader o);
Json to_json(const PhysicsRecipe& physics);

}  // namespace ov9d
