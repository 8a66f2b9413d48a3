// settle() on boxes, whose resting poses are known analytically, and on what it must refuse or
// flag: bodies outside the room, thrown out, exploding, meshes without a shape, NaN.
#include "ov9d/physics/settle.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/error_text.h"
#include "physics_test_util.h"

namespace ov9d {
namespace {

using test::box_mesh;
using test::error_of;

const Vec3 kBoxSize(100, 60, 40);

PhysicsBody body_at(const Mesh* mesh, const Vec3& t, const Mat3& R = Mat3::Identity()) {
    PhysicsBody body;
    body.mesh = mesh;
    body.world_from_model = {R, t};
    return body;
}

TEST(SettleBox, DroppedFlatRestsAtHalfItsHeightPlusTheMargin) {
    const Mesh box = box_mesh(kBoxSize);
    const PhysicsSettings s;
    const SettleResult r = settle({body_at(&box, Vec3(30, -20, 200))}, Room{}, s);
    ASSERT_TRUE(r.at_rest);
    EXPECT_DOUBLE_EQ(r.simulated_s, s.min_s);  // at rest at the first check it may stop at
    const RigidTransform& pose = r.world_from_model[0];
    // Bullet's collision surface is the margin outside the hull: the box stands on it.
    EXPECT_NEAR(pose.t.z(), kBoxSize.z() / 2 + s.margin_mm, 0.05);
    EXPECT_NEAR(pose.t.x(), 30, 0.05);
    EXPECT_NEAR(pose.t.y(), -20, 0.05);
    EXPECT_LT(rotation_angle(pose.R), 1e-4);
    EXPECT_TRUE(r.in_room[0]);
    EXPECT_FALSE(r.exploded);
}

TEST(SettleBox, DroppedTiltedEndsOnAFace) {
    const Mesh box = box_mesh(kBoxSize);
    const PhysicsSettings s;
    for (double angle : {0.3, 0.7, 1.2, 2.0}) {
        SCOPED_TRACE(angle);
        const Mat3 tilt = axis_angle(Vec3(1, 0.3, 0.2), angle);
        const SettleResult r = settle({body_at(&box, Vec3(0, 0, 200), tilt)}, Room{}, s);
        ASSERT_TRUE(r.at_rest);
        const Mat3& R = r.world_from_model[0].R;
        // One box axis points straight up or down; the box stands at half that extent.
        int up = 0;
        for (int k = 1; k < 3; ++k)
            if (std::abs(R(2, k)) > std::abs(R(2, up))) up = k;
        EXPECT_GT(std::abs(R(2, up)), std::cos(0.001));
        EXPECT_NEAR(r.world_from_model[0].t.z(), kBoxSize[up] / 2 + s.margin_mm, 0.05);
    }
}

TEST(SettleRoom, BodyStartedOutsideTheRoomIsFlagged) {
    const Mesh box = box_mesh(kBoxSize);
    const SettleResult r =
        settle({body_at(&box, Vec3(0, 0, 100)), body_at(&box, Vec3(2500, 0, 100))}, Room{}, {});
    EXPECT_TRUE(r.in_room[0]);
    EXPECT_FALSE(r.in_room[1]);
    EXPECT_NEAR(r.world_from_model[1].t.z(), kBoxSize.z() / 2 + 1, 0.05);  // on the floor
    EXPECT_TRUE(r.at_rest);
    EXPECT_FALSE(r.exploded);
}

TEST(SettleRoom, BodyThrownOverTheWallIsFlagged) {
    const Mesh box = box_mesh(kBoxSize);
    const Room small{300, 100};
    PhysicsBody thrown = body_at(&box, Vec3(0, 0, 50));
    thrown.velocity_mm_s = Vec3(4000, 0, 2000);
    PhysicsBody tossed = body_at(&box, Vec3(0, 150, 50));
    tossed.velocity_mm_s = Vec3(1000, 0, 500);  // lands inside: damping 0.99 stops it
    const SettleResult r = settle({thrown, tossed}, small, {});
    EXPECT_FALSE(r.in_room[0]);
    EXPECT_GT(r.world_from_model[0].t.x(), small.floor_half_extent_mm);
    EXPECT_TRUE(r.in_room[1]);
    EXPECT_FALSE(r.exploded);
}

TEST(SettleExplosion, AnAbsurdSpeedIsAnExplosionNotACrash) {
    const Mesh box = box_mesh(kBoxSize);
    PhysicsBody shot = body_at(&box, Vec3(0, 0, 100));
    shot.velocity_mm_s = Vec3(0, 0, 1e6);  // 1 km/s upwards (sideways a wall might catch it)
    const SettleResult r = settle({shot, body_at(&box, Vec3(500, 0, 100))}, Room{}, {});
    EXPECT_TRUE(r.exploded);
    EXPECT_FALSE(r.at_rest);
    EXPECT_LT(r.simulated_s, 0.5);  // stopped at once, not run to max_s
}

TEST(SettleExplosion, InterpenetratingBoxesArePushedApartNotExploded) {
    // With damping 0.99 two boxes started 5 mm apart end up stacked: the bookkeeping must not
    // call every violent start an explosion.
    const Mesh box = box_mesh(kBoxSize);
    const SettleResult r =
        settle({body_at(&box, Vec3(0, 0, 50)), body_at(&box, Vec3(5, 0, 50))}, Room{}, {});
    EXPECT_FALSE(r.exploded);
    EXPECT_TRUE(r.at_rest);
    const double low = std::min(r.world_from_model[0].t.z(), r.world_from_model[1].t.z());
    const double high = std::max(r.world_from_model[0].t.z(), r.world_from_model[1].t.z());
    EXPECT_NEAR(low, 21, 0.1);
    EXPECT_NEAR(high, 21 + 40 + 2, 0.3);  // on the other, two margins between
}

Mesh mesh_of(std::vector<Eigen::Vector3f> positions, std::vector<Eigen::Vector3i> triangles,
             const std::string& name) {
    Mesh mesh;
    mesh.source = name;
    mesh.positions = std::move(positions);
    mesh.triangles = std::move(triangles);
    mesh.triangle_materials.assign(mesh.triangles.size(), 0);
    mesh.materials.resize(1);
    return mesh;
}

TEST(SettleBadInput, MeshesWithoutAShapeAreSkippedByName) {
    const Mesh box = box_mesh(kBoxSize);
    const Mesh no_triangles = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, "empty.obj");
    const Mesh needle =
        mesh_of({{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}}, {{0, 1, 2}, {1, 2, 3}}, "x");
    const Mesh point = mesh_of({{5, 5, 5}, {5, 5, 5}, {5, 5, 5}}, {{0, 1, 2}}, "point.ply");
    std::vector<PhysicsBody> bodies = {
        body_at(&no_triangles, Vec3(0, 0, 100)), body_at(&box, Vec3(0, 0, 100)),
        body_at(&needle, Vec3(200, 0, 100)), body_at(&point, Vec3(-200, 0, 100))};
    bodies[2].name = "needle";
    const SettleResult r = settle(bodies, Room{}, {});
    EXPECT_EQ(r.skipped,
              (std::vector<std::string>{"empty.obj: no triangles", "needle: all points collinear",
                                        "point.ply: all points collinear"}));
    EXPECT_TRUE(r.in_room[1]);
    EXPECT_NEAR(r.world_from_model[1].t.z(), 21, 0.05);  // the box settles as if alone
    for (int i : {0, 2, 3}) {
        EXPECT_FALSE(r.in_room[i]);
        EXPECT_TRUE(r.world_from_model[i].t == bodies[i].world_from_model.t);  // left alone
    }
}

TEST(SettleBadInput, AFlatMeshIsAPlateOfTwoMargins) {
    const Mesh quad = mesh_of({{-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}},
                              {{0, 1, 2}, {0, 2, 3}}, "quad");
    const SettleResult r = settle({body_at(&quad, Vec3(0, 0, 100))}, Room{}, {});
    EXPECT_TRUE(r.skipped.empty());
    EXPECT_TRUE(r.at_rest);
    EXPECT_NEAR(r.world_from_model[0].t.z(), 1, 0.05);
}

TEST(SettleBadInput, NonFiniteOrMissingValuesThrowNamingTheBody) {
    const Mesh box = box_mesh(kBoxSize);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    PhysicsBody good = body_at(&box, Vec3(0, 0, 100));
    good.name = "cup#3";
    const auto with = [&](auto change) {
        PhysicsBody b = good;
        change(b);
        return error_of([&] { settle({body_at(&box, Vec3(300, 0, 100)), b}, Room{}, {}); });
    };
    EXPECT_EQ(with([&](PhysicsBody& b) { b.world_from_model.t.x() = nan; }),
              "cup#3: start pose (world_from_model) is not finite");
    EXPECT_EQ(with([&](PhysicsBody& b) { b.world_from_model.R(0, 0) = 2; }),
              "cup#3: start pose (world_from_model) has a rotation that is not one");
    EXPECT_EQ(with([&](PhysicsBody& b) { b.mass_kg = nan; }),
              "cup#3: mass must be positive and finite, not nan");
    EXPECT_EQ(with([&](PhysicsBody& b) { b.mass_kg = 0; }),
              "cup#3: mass must be positive and finite, not 0");
    EXPECT_EQ(with([&](PhysicsBody& b) { b.velocity_mm_s.z() = nan; }),
              "cup#3: start velocity is not finite");
    EXPECT_EQ(with([&](PhysicsBody& b) { b.mesh = nullptr; }),
              "cup#3: physics body without a mesh");
    Mesh nan_mesh = box;
    nan_mesh.positions[3].y() = float(nan);
    EXPECT_EQ(with([&](PhysicsBody& b) { b.mesh = &nan_mesh; }),
              "cup#3: mesh has a non-finite vertex");
    EXPECT_EQ(with([](PhysicsBody&) {}), "(no error)");
}

TEST(SettleBadInput, UnnamedBodiesGoByTheirMeshOrIndex) {
    const Mesh box = box_mesh(kBoxSize, "tests/box.ply");
    PhysicsBody b = body_at(&box, Vec3(0, 0, 100));
    EXPECT_EQ(body_name(b, 4), "tests/box.ply");
    b.mesh = nullptr;
    EXPECT_EQ(body_name(b, 4), "body 4");
    EXPECT_EQ(error_of([&] { settle({b}, Room{}, {}); }), "body 0: physics body without a mesh");
}

TEST(SettleBadInput, SettingsOutOfRangeThrow) {
    const Mesh box = box_mesh(kBoxSize);
    PhysicsSettings s;
    s.substeps = 0;
    EXPECT_EQ(error_of([&] { settle({body_at(&box, Vec3(0, 0, 100))}, Room{}, s); }),
              "physics settings: needs substeps and solver_iterations > 0");
    EXPECT_EQ(error_of([&] {
                  settle({body_at(&box, Vec3(0, 0, 100))}, Room{0, 100}, {});
              }),
              "physics settings: needs a room with positive floor_half_extent_mm and "
              "wall_height_mm");
}

TEST(SettleBadInput, NoBodiesIsAnEmptyResult) {
    const SettleResult r = settle({}, Room{}, {});
    EXPECT_TRUE(r.world_from_model.empty());
    EXPECT_TRUE(r.at_rest);
    EXPECT_FALSE(r.exploded);
}

}  // namespace
}  // namespace ov9d
