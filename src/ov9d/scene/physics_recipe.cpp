#include "ov9d/scene/physics_recipe.h"

namespace ov9d {

namespace {

double positive(JsonReader& o, const char* key, double fallback) {
    const double v = o.number(key, fallback);
    if (!(v > 0)) o.fail(key, "must be positive");
    return v;
}

double non_negative(JsonReader& o, const char* key, double fallback) {
    const double v = o.number(key, fallback);
    if (!(v >= 0)) o.fail(key, "must not be negative");
    return v;
}

double fraction(JsonReader& o, const char* key, double fallback) {
    const double v = o.number(key, fallback);
    if (!(v >= 0 && v <= 1)) o.fail(key, "must lie within [0, 1]");
    return v;
}

int count(JsonReader& o, const char* key, int fallback, int max) {
    const int v = o.integer(key, fallback);
    if (v < 1 || v > max) o.fail(key, "must be in [1, " + std::to_string(max) + "]");
    return v;
}

}  // namespace

PhysicsRecipe read_physics_recipe(JsonReader o) {
    PhysicsRecipe p;
    p.collision_margin_mm = non_negative(o, "collision_margin_mm", p.collision_margin_mm);
    p.friction = non_negative(o, "friction", p.friction);
    p.linear_damping = fraction(o, "linear_damping", p.linear_damping);
    p.angular_damping = fraction(o, "angular_damping", p.angular_damping);
    p.mass_kg = positive(o, "mass_kg", p.mass_kg);
    p.gravity_mm_s2 = non_negative(o, "gravity_mm_s2", p.gravity_mm_s2);
    p.frame_rate_hz = positive(o, "frame_rate_hz", p.frame_rate_hz);
    p.substeps_per_frame = count(o, "substeps_per_frame", p.substeps_per_frame, 1000);
    p.solver_iterations = count(o, "solver_iterations", p.solver_iterations, 1000);
    p.min_time_s = non_negative(o, "min_time_s", p.min_time_s);
    p.max_time_s = positive(o, "max_time_s", p.max_time_s);
    if (p.max_time_s < p.min_time_s) o.fail("max_time_s", "is below min_time_s");
    if (p.max_time_s > 3600) o.fail("max_time_s", "must be at most 3600");
    p.check_interval_s = positive(o, "check_interval_s", p.check_interval_s);
    p.rest_speed_mm_s = positive(o, "rest_speed_mm_s", p.rest_speed_mm_s);
    p.rest_angular_speed_rad_s =
        positive(o, "rest_angular_speed_rad_s", p.rest_angular_speed_rad_s);
    return p;
}

Json to_json(const PhysicsRecipe& p) {
    return Json{{"collision_margin_mm", p.collision_margin_mm},
                {"friction", p.friction},
                {"linear_damping", p.linear_damping},
                {"angular_damping", p.angular_damping},
                {"mass_kg", p.mass_kg},
                {"gravity_mm_s2", p.gravity_mm_s2},
                {"frame_rate_hz", p.frame_rate_hz},
                {"substeps_per_frame", p.substeps_per_frame},
                {"solver_iterations", p.solver_iterations},
                {"min_time_s", p.min_time_s},
                {"max_time_s", p.max_time_s},
                {"check_interval_s", p.check_interval_s},
                {"rest_speed_mm_s", p.rest_speed_mm_s},
                {"rest_angular_speed_rad_s", p.rest_angular_speed_rad_s}};
}

}  // namespace ov9d
