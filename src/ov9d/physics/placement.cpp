#include "ov9d/physics/placement.h"

#include <string>

#include "ov9d/core/error.h"
#include "ov9d/physics/body_checks.h"
#include "ov9d/physics/collision_shape.h"
#include "ov9d/physics/physics_world.h"

namespace ov9d {
namespace {

RigidTransform checked_sample(const PoseSampler& sample_pose, int body, int attempt,
                              const std::string& name) {
    const RigidTransform pose = sample_pose(body, attempt);
    if (!is_finite(pose) || !is_rotation(pose.R, 1e-4))
        throw Error(name, "sampled pose " + std::to_string(attempt) + " is not a finite rigid one");
    return pose;
}

}  // namespace

std::vector<RigidTransform> place_without_overlap(const std::vector<PhysicsBody>& bodies,
                                                  const Room& room, const PoseSampler& sample_pose,
                                                  int max_attempts,
                                                  const PhysicsSettings& settings) {
    check_physics_settings(settings, room);
    for (int i = 0; i < int(bodies.size()); ++i) check_body(bodies[i], body_name(bodies[i], i));

    PhysicsWorld world(settings);
    world.add_room(room);
    std::vector<RigidTransform> poses;
    for (int i = 0; i < int(bodies.size()); ++i) {
        const std::string name = body_name(bodies[i], i);
        std::string why_not;
        const auto hull = collision_hull(*bodies[i].mesh, settings.margin_mm, &why_not);
        poses.push_back(checked_sample(sample_pose, i, 0, name));
        if (!hull) continue;
        const int b = world.add_body(*hull, bodies[i].mass_kg, poses.back());
        int attempt = 1;
        for (; world.overlaps_anything(b) && attempt < max_attempts; ++attempt) {
            poses.back() = checked_sample(sample_pose, i, attempt, name);
            world.set_pose(b, poses.back());
        }
        if (world.overlaps_anything(b))
            throw Error(name, "no pose without overlap in " + std::to_string(max_attempts) +
                                  " attempts (object " + std::to_string(i) + " of " +
                                  std::to_string(bodies.size()) + ")");
    }
    return poses;
}

}  // namespace ov9d
