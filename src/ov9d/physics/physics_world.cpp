#include "ov9d/physics/physics_world.h"

#include <vector>

#include <btBulletDynamicsCommon.h>

namespace ov9d {
namespace {

// Bullet works in metres: its tolerances (contact breaking threshold, sleeping thresholds,
// penetration slop) are tuned for metre-sized scenes, so millimetres are converted here, at
// the boundary, and nowhere else. Debian's Bullet (pkg-config's bullet) is single precision:
// poses come back rounded to floats, under a micrometre anywhere in a 2 m room.
constexpr double kMetresPerMm = 1e-3;
constexpr double kGravity_m_s2 = 9.81;
// Wall thickness: only thick enough that a body pushed against a wall cannot tunnel through.
constexpr double kWallThickness_m = 0.2;
// Closer than this (negative distance, metres) is an overlap; less is round-off of touching.
constexpr double kOverlapTolerance_m = 1e-5;

btVector3 to_bt(const Vec3& v, double scale = 1) {
    return btVector3(btScalar(v.x() * scale), btScalar(v.y() * scale), btScalar(v.z() * scale));
}

Vec3 from_bt(const btVector3& v, double scale = 1) {
    return Vec3(double(v.x()), double(v.y()), double(v.z())) * scale;
}

btTransform to_bt(const RigidTransform& T_mm) {
    btMatrix3x3 basis;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) basis[r][c] = btScalar(T_mm.R(r, c));
    return btTransform(basis, to_bt(T_mm.t, kMetresPerMm));
}

RigidTransform from_bt(const btTransform& T_m) {
    RigidTransform out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.R(r, c) = double(T_m.getBasis()[r][c]);
    out.t = from_bt(T_m.getOrigin(), 1 / kMetresPerMm);
    return out;
}

struct OverlapCallback : btCollisionWorld::ContactResultCallback {
    bool overlap = false;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
        if (cp.getDistance() < -kOverlapTolerance_m) overlap = true;
        return 0;
    }
};

}  // namespace

struct PhysicsWorld::Impl {
    PhysicsSettings settings;
    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher{&configuration};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btRigidBody>> statics;
    std::vector<std::unique_ptr<btRigidBody>> bodies;  // in the order added
    std::vector<Vec3> centre_of_mass_mm;               // per body, model frame

    explicit Impl(const PhysicsSettings& s) : settings(s) {}
    ~Impl() {
        for (auto& b : bodies) world.removeRigidBody(b.get());
        for (auto& b : statics) world.removeRigidBody(b.get());
    }
    void add_static(std::unique_ptr<btCollisionShape> shape, const btVector3& origin);
};

void PhysicsWorld::Impl::add_static(std::unique_ptr<btCollisionShape> shape,
                                    const btVector3& origin) {
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
    info.m_startWorldTransform.setOrigin(origin);
    info.m_friction = btScalar(settings.friction);
    statics.push_back(std::make_unique<btRigidBody>(info));
    world.addRigidBody(statics.back().get());
    shapes.push_back(std::move(shape));
}

PhysicsWorld::PhysicsWorld(const PhysicsSettings& settings)
    : impl_(std::make_unique<Impl>(settings)) {
    // Several contact points per body on the floor from the first touch (perturbed support
    // queries), not one that grows over later steps: a body lands flat instead of rocking.
    impl_->configuration.setPlaneConvexMultipointIterations();
    impl_->world.setGravity(btVector3(0, 0, btScalar(-kGravity_m_s2)));
    impl_->world.getSolverInfo().m_numIterations = settings.solver_iterations;
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::add_room(const Room& room) {
    const double half_m = room.floor_half_extent_mm * kMetresPerMm;
    const double height_m = room.wall_height_mm * kMetresPerMm;
    // The floor is infinite, so a body that leaves the room still lands and rests (flagged by
    // settle()) instead of falling until it looks exploded.
    impl_->add_static(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0),
                      btVector3(0, 0, 0));
    const double t = kWallThickness_m, along = half_m + t;
    for (int axis = 0; axis < 2; ++axis)
        for (int side : {-1, 1}) {
            const btVector3 half = axis == 0 ? btVector3(t / 2, along, height_m / 2)
                                             : btVector3(along, t / 2, height_m / 2);
            btVector3 origin(0, 0, btScalar(height_m / 2));
            origin[axis] = btScalar(side * (half_m + t / 2));
            auto wall = std::make_unique<btBoxShape>(half);
            wall->setMargin(btScalar(impl_->settings.margin_mm * kMetresPerMm));
            impl_->add_static(std::move(wall), origin);
        }
}

int PhysicsWorld::add_body(const CollisionHull& hull, double mass_kg,
                           const RigidTransform& world_from_model, const Vec3& velocity_mm_s) {
    // Bullet rotates a body about its shape's origin: the hull is moved to its centre of mass.
    auto shape = std::make_unique<btConvexHullShape>();
    for (const Vec3& v : hull.vertices_mm)
        shape->addPoint(to_bt(v - hull.centre_of_mass_mm, kMetresPerMm), false);
    shape->recalcLocalAabb();
    shape->setMargin(btScalar(hull.margin_mm * kMetresPerMm));
    btVector3 inertia(0, 0, 0);
    shape->calculateLocalInertia(btScalar(mass_kg), inertia);

    const PhysicsSettings& s = impl_->settings;
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass_kg), nullptr, shape.get(), inertia);
    info.m_friction = btScalar(s.friction);
    info.m_linearDamping = btScalar(s.linear_damping);
    info.m_angularDamping = btScalar(s.angular_damping);
    // Asleep only when it would count as at rest anyway: Bullet's defaults (0.8 m/s, 1 rad/s)
    // would freeze a body still sliding.
    info.m_linearSleepingThreshold = btScalar(s.rest_speed_mm_s * kMetresPerMm);
    info.m_angularSleepingThreshold = btScalar(s.rest_angular_rad_s);
    auto body = std::make_unique<btRigidBody>(info);
    body->setLinearVelocity(to_bt(velocity_mm_s, kMetresPerMm));
    impl_->centre_of_mass_mm.push_back(hull.centre_of_mass_mm);
    impl_->bodies.push_back(std::move(body));
    impl_->shapes.push_back(std::move(shape));
    const int index = int(impl_->bodies.size()) - 1;
    set_pose(index, world_from_model);
    impl_->world.addRigidBody(impl_->bodies.back().get());
    return index;
}

void PhysicsWorld::set_pose(int body, const RigidTransform& world_from_model) {
    const Vec3& com = impl_->centre_of_mass_mm[body];
    const RigidTransform world_from_com{world_from_model.R, world_from_model * com};
    btRigidBody* b = impl_->bodies[body].get();
    b->setCenterOfMassTransform(to_bt(world_from_com));
    if (b->getBroadphaseHandle()) impl_->world.updateSingleAabb(b);
}

bool PhysicsWorld::overlaps_anything(int body) const {
    OverlapCallback callback;
    impl_->world.contactTest(impl_->bodies[body].get(), callback);
    return callback.overlap;
}

void PhysicsWorld::step(double dt_s) {
    // maxSubSteps 0: exactly one step of dt_s, no accumulator (whose float sums would
    // occasionally drop or add a step) and no interpolated motion states.
    impl_->world.stepSimulation(btScalar(dt_s), 0, btScalar(dt_s));
}

BodyState PhysicsWorld::state(int body) const {
    const btRigidBody* b = impl_->bodies[body].get();
    const RigidTransform world_from_com = from_bt(b->getCenterOfMassTransform());
    BodyState out;
    out.world_from_model = {world_from_com.R,
                            world_from_com.t - world_from_com.R * impl_->centre_of_mass_mm[body]};
    out.velocity_mm_s = from_bt(b->getLinearVelocity(), 1 / kMetresPerMm);
    out.angular_velocity_rad_s = from_bt(b->getAngularVelocity());
    return out;
}

int PhysicsWorld::body_count() const {
    return int(impl_->bodies.size());
}

}  // namespace ov9d
