// place_without_overlap(): poses that overlap nothing, by Bullet's contact test and by an
// independent inside test, and a clear error when no pose can be found.
#include "ov9d/physics/placement.h"

#include <limits>

#include <gtest/gtest.h>

#include "common/error_text.h"
#include "ov9d/physics/collision_shape.h"
#include "ov9d/physics/physics_world.h"
#include "test_scene.h"

namespace ov9d {
namespace {

TEST(Placement, PosesOverlapNeitherEachOtherNorTheFloor) {
    const test::TestScene scene = test::make_test_scene(20, 7);
    const int n = int(scene.bodies.size());
    // Bullet's own contact test, each body against all the others and the room.
    PhysicsWorld world{PhysicsSettings{}};
    world.add_room(Room{});
    for (const PhysicsBody& b : scene.bodies) {
        std::string why_not;
        world.add_body(*collision_hull(*b.mesh, 1, &why_not), 1, b.world_from_model);
    }
    for (int i = 0; i < n; ++i) EXPECT_FALSE(world.overlaps_anything(i)) << scene.bodies[i].name;
    // The independent one: no surface sample inside another mesh's hull, none below the floor.
    for (int a = 0; a < n; ++a) {
        EXPECT_GT(test::lowest_z(scene.measured[a], scene.bodies[a].world_from_model), 0);
        for (int b = 0; b < n; ++b)
            if (a != b) {
                EXPECT_LT(test::penetration(scene.measured[a], scene.bodies[a].world_from_model,
                                            scene.measured[b], scene.bodies[b].world_from_model),
                          0)
                    << scene.bodies[a].name << " in " << scene.bodies[b].name;
            }
    }
}

TEST(Placement, OverlappingSamplesAreRetriedAndTheResultIsRepeatable) {
    const Mesh box = test::box_mesh(Vec3(100, 100, 100));
    std::vector<PhysicsBody> bodies(3);
    for (auto& b : bodies) b.mesh = &box;
    // Every body's first two samples are the same spot; its third is its own.
    std::vector<std::pair<int, int>> calls;
    const PoseSampler sampler = [&](int body, int attempt) {
        calls.emplace_back(body, attempt);
        RigidTransform pose;
        pose.t = attempt < 2 ? Vec3(0, 0, 200) : Vec3(300.0 * body, 0, 200);
        return pose;
    };
    const auto poses = place_without_overlap(bodies, Room{}, sampler, 10);
    EXPECT_EQ(calls, (std::vector<std::pair<int, int>>{
                         {0, 0}, {1, 0}, {1, 1}, {1, 2}, {2, 0}, {2, 1}, {2, 2}}));
    EXPECT_EQ(poses[0].t, Vec3(0, 0, 200));
    EXPECT_EQ(poses[1].t, Vec3(300, 0, 200));
    EXPECT_EQ(poses[2].t, Vec3(600, 0, 200));
    calls.clear();
    EXPECT_EQ(place_without_overlap(bodies, Room{}, sampler, 10)[2].t, poses[2].t);
}

TEST(Placement, AnImpossibleRequestNamesTheObject) {
    // 20 boxes of 200 mm in a box of ±10 mm × ±10 mm × [150, 160] mm: the second has no room.
    const Mesh big = test::box_mesh(Vec3(200, 200, 200));
    std::vector<PhysicsBody> bodies(20);
    for (int i = 0; i < 20; ++i) {
        bodies[i].mesh = &big;
        bodies[i].name = "crate#" + std::to_string(i);
    }
    const PoseSampler tiny = [](int body, int attempt) {
        Rng rng(3, RngPurpose::Layout, std::uint64_t(body), std::uint64_t(attempt));
        RigidTransform pose;
        pose.R = test::uniform_rotation(rng);
        const double z = rng.uniform(150, 160), y = rng.uniform(-10, 10), x = rng.uniform(-10, 10);
        pose.t = Vec3(x, y, z);
        return pose;
    };
    EXPECT_EQ(test::error_of([&] { place_without_overlap(bodies, Room{}, tiny, 50); }),
              "crate#1: no pose without overlap in 50 attempts (object 1 of 20)");
}

TEST(Placement, ABodyThatCannotFitTheRoomIsAnError) {
    const Mesh wide = test::box_mesh(Vec3(1000, 100, 100));
    PhysicsBody b;
    b.mesh = &wide;
    b.name = "plank";
    const PoseSampler centre = [](int, int) {
        return RigidTransform{Mat3::Identity(), Vec3(0, 0, 100)};
    };
    EXPECT_EQ(test::error_of([&] {
                  place_without_overlap({b}, Room{300, 500}, centre, 5);
              }),
              "plank: no pose without overlap in 5 attempts (object 0 of 1)");
}

TEST(Placement, BadSamplesAndBodiesThrow) {
    const Mesh box = test::box_mesh(Vec3(10, 10, 10));
    PhysicsBody b;
    b.mesh = &box;
    b.name = "die";
    const PoseSampler nan = [](int, int) {
        RigidTransform pose;
        pose.t.x() = std::numeric_limits<double>::quiet_NaN();
        return pose;
    };
    EXPECT_EQ(test::error_of([&] { place_without_overlap({b}, Room{}, nan, 5); }),
              "die: sampled pose 0 is not a finite rigid one");
    b.mass_kg = -1;
    EXPECT_EQ(
        test::error_of([&] { place_without_overlap({b}, Room{}, test::drop_box_sampler(1), 5); }),
        "die: mass must be positive and finite, not -1");
}

TEST(Placement, ABodyWithoutAShapeTakesItsFirstSample) {
    Mesh empty;
    empty.source = "empty.obj";
    empty.positions = {{0, 0, 0}};
    PhysicsBody b;
    b.mesh = &empty;
    const PoseSampler sampler = test::drop_box_sampler(5);
    const auto poses = place_without_overlap({b}, Room{}, sampler, 5);
    EXPECT_TRUE(poses[0].t == sampler(0, 0).t);
}

}  // namespace
}  // namespace ov9d
