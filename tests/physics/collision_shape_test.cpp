// collision_hull(): the hull Bullet gets, measured against qhull's hull of the same mesh.
#include "ov9d/physics/collision_shape.h"

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mesh/mesh_test_util.h"
#include "reference_hull.h"
#include "render/render_test_util.h"
#include "test_meshes.h"

namespace ov9d {
namespace {

using test::depth_inside;
using test::reference_hull;

// How far the mesh's vertices stick out of the collision hull (≤ 0: none outside).
double worst_outside(const Mesh& mesh, const CollisionHull& hull) {
    const auto planes = reference_hull(hull.vertices_mm);
    double worst = -1e9;
    for (const Eigen::Vector3f& p : mesh.positions)
        worst = std::max(worst, -depth_inside(planes, p.cast<double>()));
    return worst;
}

TEST(CollisionShape, ABoxKeepsItsEightCornersAndItsCentre) {
    const Mesh box = test::box_mesh(Vec3(100, 60, 40));
    std::string why_not;
    const auto hull = collision_hull(box, 1, &why_not);
    ASSERT_TRUE(hull);
    EXPECT_EQ(hull->vertices_mm.size(), 8u);
    EXPECT_EQ(hull->margin_mm, 1);
    EXPECT_LT(hull->centre_of_mass_mm.norm(), 1e-9);
    EXPECT_LT(worst_outside(box, *hull), 1e-4);
}

TEST(CollisionShape, TheCentreOfMassIsTheVolumesNotTheBoundingBoxs) {
    // A tetrahedron's centroid is the mean of its corners: (2.5, 2.5, 2.5) for this one, while
    // its bounding box's centre is (5, 5, 5).
    Mesh tet;
    tet.positions = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}};
    tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    std::string why_not;
    const auto hull = collision_hull(tet, 1, &why_not);
    ASSERT_TRUE(hull);
    EXPECT_LT((hull->centre_of_mass_mm - Vec3(2.5, 2.5, 2.5)).norm(), 1e-4);
}

TEST(CollisionShape, SimplifiedHullsStayWithinAQuarterMillimetre) {
    for (const auto& [file, mm_per_unit] :
         std::vector<std::pair<const char*, double>>{{"cylinder.stl", 10},
                                                     {"teapot.stl", 2},
                                                     {"fuze.obj", 1000},
                                                     {"Duck.glb", 100},
                                                     {"bunny.ply", 1000}}) {
        SCOPED_TRACE(file);
        test::LogCapture quiet;
        const Model model = test::load_scaled(file, mm_per_unit);
        std::string why_not;
        const auto hull = collision_hull(model.mesh, 1, &why_not);
        ASSERT_TRUE(hull);
        const double outside = worst_outside(model.mesh, *hull);
        std::printf("%s: %zu hull vertices, mesh at most %.3f mm outside\n", file,
                    hull->vertices_mm.size(), outside);
        EXPECT_LE(int(hull->vertices_mm.size()), kMaxHullVertices);
        EXPECT_LT(outside, 0.25);
        // And every collision vertex on the mesh's own hull (within qhull's round-off): a subset
        // of the mesh's vertices, not an approximation.
        const auto mesh_hull = reference_hull(test::vertices_of(model.mesh));
        for (const Vec3& v : hull->vertices_mm) EXPECT_GT(depth_inside(mesh_hull, v), -1e-9);
    }
}

TEST(CollisionShape, ALargeSmoothScanHitsTheCapWithinTheMargin) {
    // 250 mm across, every point on its hull: 0.25 mm would take more than the cap. The second
    // has more points than are taken whole (they are first binned by direction).
    for (const int rings : {100, 200}) {
        const Mesh sphere = test::uv_sphere_mesh(125, rings, 2 * rings);
        SCOPED_TRACE(sphere.positions.size());
        std::string why_not;
        const auto hull = collision_hull(sphere, 1, &why_not);
        ASSERT_TRUE(hull);
        EXPECT_EQ(int(hull->vertices_mm.size()), kMaxHullVertices);
        const double outside = worst_outside(sphere, *hull);
        std::printf("sphere r = 125 mm, %zu points: mesh at most %.3f mm outside\n",
                    sphere.positions.size(), outside);
        EXPECT_GT(outside, 0.25);
        EXPECT_LT(outside, 1.0);  // still inside the margin Bullet adds
    }
}

TEST(CollisionShape, SameMeshSameHull) {
    test::LogCapture quiet;
    const Model model = test::load_scaled("bunny.ply", 1000);
    std::string why_not;
    const auto a = collision_hull(model.mesh, 1, &why_not),
               b = collision_hull(model.mesh, 1, &why_not);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->vertices_mm, b->vertices_mm);
    EXPECT_TRUE(a->centre_of_mass_mm == b->centre_of_mass_mm);
}

}  // namespace
}  // namespace ov9d
