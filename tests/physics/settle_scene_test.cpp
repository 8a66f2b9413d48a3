// settle() on a scene of 20 real meshes, measured with an inside test of its own (qhull's hulls
// of the meshes, surface samples): no interpenetration, every object supported and at rest, the
// same poses bit for bit on a second run.
#include <algorithm>
#include <cstdio>
#include <thread>

#include <gtest/gtest.h>

#include "test_scene.h"

namespace ov9d {
namespace {

using test::TestScene;

class SettledScene : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        // Dropped into ±100 mm rather than the generator's ±300 mm, so that they pile up.
        scene_ = new TestScene(test::make_test_scene(20, 1, 100));
        result_ = new SettleResult(settle(scene_->bodies, Room{}, PhysicsSettings{}));
    }
    static void TearDownTestSuite() {
        delete scene_;
        delete result_;
    }
    static int count() { return int(scene_->bodies.size()); }
    static const RigidTransform& pose(int i) { return result_->world_from_model[i]; }
    static double penetration(int a, int b) {
        return test::penetration(scene_->measured[a], pose(a), scene_->measured[b], pose(b));
    }
    static TestScene* scene_;
    static SettleResult* result_;
};

TestScene* SettledScene::scene_ = nullptr;
SettleResult* SettledScene::result_ = nullptr;

TEST_F(SettledScene, SettlesWithinTheTimeLimitWithEveryObjectInTheRoom) {
    ASSERT_EQ(count(), 20);
    EXPECT_TRUE(result_->at_rest);
    EXPECT_FALSE(result_->exploded);
    EXPECT_TRUE(result_->skipped.empty());
    EXPECT_GE(result_->simulated_s, 3.0);
    EXPECT_LE(result_->simulated_s, 10.0);
    for (int i = 0; i < count(); ++i) EXPECT_TRUE(result_->in_room[i]) << scene_->bodies[i].name;
}

TEST_F(SettledScene, NoTwoObjectsInterpenetrate) {
    // Each collision surface lies 1 mm (the margin) outside a hull within 0.25 mm of the mesh's:
    // resting bodies sink into each other's margins (2 mm together), by up to 2.2 mm here,
    // which leaves the meshes 0.23 mm deep in each other's hulls at worst.
    double deepest = -1e9;
    for (int a = 0; a < count(); ++a)
        for (int b = 0; b < count(); ++b) {
            if (a == b) continue;
            const double p = penetration(a, b);
            deepest = std::max(deepest, p);
            EXPECT_LT(p, 1.0) << scene_->bodies[a].name << " into " << scene_->bodies[b].name;
        }
    std::printf("deepest sample inside another object's hull: %.3f mm (< 0: none inside)\n",
                deepest);
    int on_others = 0;
    for (int a = 0; a < count(); ++a)
        if (test::lowest_z(scene_->measured[a], pose(a)) > 2.0) ++on_others;
    std::printf("%d of %d objects do not touch the floor\n", on_others, count());
}

TEST_F(SettledScene, EveryObjectRestsOnTheFloorOrOnAnother) {
    const PhysicsSettings s;
    for (int i = 0; i < count(); ++i) {
        SCOPED_TRACE(scene_->bodies[i].name);
        const double low = test::lowest_z(scene_->measured[i], pose(i));
        EXPECT_GT(low, -0.5);  // not sunk into the floor beyond the simplification
        double nearest = 1e9;
        for (int j = 0; j < count(); ++j)
            if (j != i) nearest = std::min(nearest, -penetration(i, j));
        // On the floor (its margin, 1 mm, above it) or within both margins of another's hull.
        EXPECT_TRUE(low < 2.0 || nearest < 3.0)
            << "lowest point " << low << " mm, nearest " << nearest << " mm";
        EXPECT_LT(result_->speed_mm_s[i], s.rest_speed_mm_s);
        EXPECT_LT(result_->angular_speed_rad_s[i], s.rest_angular_rad_s);
    }
}

TEST_F(SettledScene, SameInputSamePosesBitForBit) {
    const SettleResult again = settle(scene_->bodies, Room{}, PhysicsSettings{});
    EXPECT_EQ(again.simulated_s, result_->simulated_s);
    for (int i = 0; i < count(); ++i) {
        SCOPED_TRACE(scene_->bodies[i].name);
        EXPECT_TRUE(again.world_from_model[i].R == pose(i).R);  // exact, not approximate
        EXPECT_TRUE(again.world_from_model[i].t == pose(i).t);
        EXPECT_EQ(again.speed_mm_s[i], result_->speed_mm_s[i]);
    }
}

TEST_F(SettledScene, TwoThreadsSettlingAtOnceGetTheSamePoses) {
    // Each call has a world of its own: what the dataset generator's worker threads rely on.
    SettleResult on_thread[2];
    std::thread a([&] { on_thread[0] = settle(scene_->bodies, Room{}, PhysicsSettings{}); });
    std::thread b([&] { on_thread[1] = settle(scene_->bodies, Room{}, PhysicsSettings{}); });
    a.join();
    b.join();
    for (const SettleResult& r : on_thread)
        for (int i = 0; i < count(); ++i) {
            EXPECT_TRUE(r.world_from_model[i].R == pose(i).R) << scene_->bodies[i].name;
            EXPECT_TRUE(r.world_from_model[i].t == pose(i).t) << scene_->bodies[i].name;
        }
}

TEST_F(SettledScene, ObjectsMovedFromWhereTheyStarted) {
    // Not a test of nothing: every object fell (dropped from 0–600 mm) or at least turned.
    for (int i = 0; i < count(); ++i) {
        const RigidTransform& start = scene_->bodies[i].world_from_model;
        EXPECT_TRUE((pose(i).t - start.t).norm() > 1 ||
                    rotation_angle(pose(i).R * start.R.transpose()) > 0.01)
            << scene_->bodies[i].name;
    }
}

}  // namespace
}  // namespace ov9d
