#include "ov9d/physics/body_checks.h"

#include <cmath>
#include <sstream>

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

bool positive(double v) {
    return std::isfinite(v) && v > 0;
}

std::string number(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

}  // namespace

void check_body(const PhysicsBody& body, const std::string& name) {
    if (!body.mesh) throw Error(name, "physics body without a mesh");
    if (!positive(body.mass_kg))
        throw Error(name, "mass must be positive and finite, not " + number(body.mass_kg));
    if (!is_finite(body.world_from_model))
        throw Error(name, "start pose (world_from_model) is not finite");
    if (!is_rotation(body.world_from_model.R, 1e-4))
        throw Error(name, "start pose (world_from_model) has a rotation that is not one");
    if (!body.velocity_mm_s.allFinite()) throw Error(name, "start velocity is not finite");
    for (const Eigen::Vector3f& p : body.mesh->positions)
        if (!p.allFinite()) throw Error(name, "mesh has a non-finite vertex");
}

void check_physics_settings(const PhysicsSettings& s, const Room& room) {
    const auto require = [](bool ok, const char* what) {
        if (!ok) throw Error("physics settings", std::string("needs ") + what);
    };
    const auto fraction = [](double v) { return v >= 0 && v <= 1; };
    require(std::isfinite(s.margin_mm) && s.margin_mm >= 0, "margin_mm >= 0");
    require(std::isfinite(s.friction) && s.friction >= 0, "friction >= 0");
    require(fraction(s.linear_damping) && fraction(s.angular_damping), "damping in [0, 1]");
    require(s.substeps > 0 && s.solver_iterations > 0, "substeps and solver_iterations > 0");
    require(positive(s.frame_s) && positive(s.max_s) && positive(s.check_every_s) &&
                std::isfinite(s.min_s),
            "frame_s, max_s, check_every_s > 0 and a finite min_s");
    require(positive(s.rest_speed_mm_s) && positive(s.rest_angular_rad_s), "rest thresholds > 0");
    require(positive(room.floor_half_extent_mm) && positive(room.wall_height_mm),
            "a room with positive floor_half_extent_mm and wall_height_mm");
}

}  // namespace ov9d
