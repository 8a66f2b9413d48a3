// 3D IoU against hand-computed values: identical boxes, shifts, rotated cubes, disjoint and
// touching boxes, and the camera-frame AABB variant.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ov9d/eval/box_iou.h"
#include "ov9d/eval/convex_polyhedron.h"

namespace ov9d {
namespace {

Pose9D box(const Vec3& t, const Vec3& size, const Mat3& R = Mat3::Identity()) {
    Pose9D p;
    p.R = R;
    p.t = t;
    p.size = size;
    return p;
}

TEST(BoxIou, IdenticalBoxesGiveOne) {
    const Pose9D a = box(Vec3(10, -20, 800), Vec3(80, 120, 60), axis_angle(Vec3(1, 2, 3), 0.7));
    EXPECT_NEAR(box_iou(a, a), 1.0, 1e-12);
    EXPECT_NEAR(box_iou(a, a, IouKind::Aabb), 1.0, 1e-12);
}

TEST(BoxIou, HalfWidthShiftGivesOneThird) {
    // Overlap half of each: IoU = (1/2) / (1 + 1 − 1/2) = 1/3, along any of the box's own axes.
    const Mat3 R = axis_angle(Vec3(0.2, -1, 0.4), 1.3);
    const Vec3 size(80, 40, 20);
    for (int axis = 0; axis < 3; ++axis) {
        const Vec3 shift = R.col(axis) * (0.5 * size[axis]);
        EXPECT_NEAR(box_iou(box(Vec3(0, 0, 500), size, R), box(Vec3(0, 0, 500) + shift, size, R)),
                    1.0 / 3.0, 1e-12)
            << axis;
    }
}

TEST(BoxIou, CubeRotated45DegreesAboutItsAxis) {
    // A unit cube and the same cube turned 45° about z: the overlap is the regular octagon of
    // area 2(√2 − 1) times the height; IoU = a / (2 − a) with a = 2(√2 − 1).
    const double a = 2 * (std::sqrt(2.0) - 1);
    const Pose9D c = box(Vec3(0, 0, 0), Vec3(1, 1, 1));
    const Pose9D r = box(Vec3(0, 0, 0), Vec3(1, 1, 1), axis_angle(Vec3::UnitZ(), M_PI / 4));
    EXPECT_NEAR(box_iou(c, r), a / (2 - a), 1e-12);
    // Camera-frame AABBs: the turned cube's is √2 × √2 × 1, containing the other.
    EXPECT_NEAR(box_iou(c, r, IouKind::Aabb), 1.0 / 2.0, 1e-12);
}

TEST(BoxIou, ContainedDisjointAndTouching) {
    const Pose9D big = box(Vec3(0, 0, 500), Vec3(100, 100, 100));
    const Pose9D small = box(Vec3(10, 0, 500), Vec3(50, 50, 50), axis_angle(Vec3(1, 1, 0), 0.3));
    EXPECT_NEAR(box_iou(big, small), 50.0 * 50 * 50 / (100.0 * 100 * 100), 1e-12);
    EXPECT_EQ(box_iou(big, box(Vec3(300, 0, 500), Vec3(100, 100, 100))), 0.0);
    EXPECT_NEAR(box_iou(big, box(Vec3(100, 0, 500), Vec3(100, 100, 100))), 0.0, 1e-12);
    EXPECT_EQ(box_iou(big, box(Vec3(0, 0, 500), Vec3(0, 10, 10))), 0.0);  // empty box
}

TEST(BoxIou, SymmetricAndAgreesWithMonteCarlo) {
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 20; ++trial) {
        const Pose9D a = box(Vec3(u(gen), u(gen), u(gen)) * 20,
                             Vec3(60 + 30 * u(gen), 60 + 30 * u(gen), 60 + 30 * u(gen)),
                             axis_angle(Vec3(u(gen), u(gen), u(gen)), 3 * u(gen)));
        const Pose9D b = box(Vec3(u(gen), u(gen), u(gen)) * 20,
                             Vec3(60 + 30 * u(gen), 60 + 30 * u(gen), 60 + 30 * u(gen)),
                             axis_angle(Vec3(u(gen), u(gen), u(gen)), 3 * u(gen)));
        const double iou = box_iou(a, b);
        EXPECT_NEAR(iou, box_iou(b, a), 1e-9);
        // Monte Carlo over a's box: the fraction inside b gives the intersection.
        int inside = 0;
        const int n = 200000;
        for (int i = 0; i < n; ++i) {
            const Vec3 p = a.R * Vec3(u(gen), u(gen), u(gen)).cwiseProduct(0.5 * a.size) + a.t;
            const Vec3 q = b.R.transpose() * (p - b.t);
            inside += (q.cwiseAbs().array() <= 0.5 * b.size.array()).all();
        }
        const double inter = a.size.prod() * inside / n;
        const double mc = inter / (a.size.prod() + b.size.prod() - inter);
        EXPECT_NEAR(iou, mc, 0.005) << trial;
    }
}

TEST(ConvexPolyhedron, BoxVolumeAndClipping) {
    const ConvexPolyhedron b =
        box_polyhedron(axis_angle(Vec3(1, 0, 1), 0.4), Vec3(5, 6, 7), Vec3(2, 3, 4));
    EXPECT_NEAR(volume(b), 24.0, 1e-12);
    // A plane through the centre halves it; one beyond it keeps all; one before it, nothing.
    const Vec3 n = Vec3(1, 2, 2).normalized();
    EXPECT_NEAR(volume(clip(b, n, n.dot(Vec3(5, 6, 7)), 1e-9)), 12.0, 1e-9);
    EXPECT_NEAR(volume(clip(b, n, 1000, 1e-9)), 24.0, 1e-12);
    EXPECT_EQ(volume(clip(b, n, -1000, 1e-9)), 0.0);
}

}  // namespace
}  // namespace ov9d
