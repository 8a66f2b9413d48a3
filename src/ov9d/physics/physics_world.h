// A Bullet dynamics world behind a Bullet-free face: the room, convex bodies, stepping, contact
// queries. settle() and place_without_overlap() are written against it; nothing else in the
// library sees Bullet. Millimetres and the model frame outside, metres and the body's centre of
// mass inside.
#pragma once

#include <memory>

#include "ov9d/core/transform.h"
#include "ov9d/physics/collision_shape.h"
#include "ov9d/physics/settle.h"

namespace ov9d {

struct BodyState {
    RigidTransform world_from_model;
    Vec3 velocity_mm_s = Vec3::Zero();  // of the centre of mass
    Vec3 angular_velocity_rad_s = Vec3::Zero();
};

class PhysicsWorld {
  public:
    // Gravity, solver iterations and the friction and damping every body gets.
    explicit PhysicsWorld(const PhysicsSettings& settings);
    ~PhysicsWorld();
    PhysicsWorld(const PhysicsWorld&) = delete;
    PhysicsWorld& operator=(const PhysicsWorld&) = delete;

    // The floor plane and four walls, static.
    void add_room(const Room& room);
    // A dynamic body (its hull copied); returns its index (0, 1, … in the order added).
    int add_body(const CollisionHull& hull, double mass_kg, const RigidTransform& world_from_model,
                 const Vec3& velocity_mm_s = Vec3::Zero());
    void set_pose(int body, const RigidTransform& world_from_model);

    // Whether the body's collision surface (margin included) overlaps any other body or the
    // room's (touching within round-off counts as apart).
    bool overlaps_anything(int body) const;

    // One step of dt_s, no interpolation.
    void step(double dt_s);
    BodyState state(int body) const;
    int body_count() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ov9d
