#include "ov9d/mesh/model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "mesh_test_util.h"
#include "ov9d/core/error.h"
#include "ov9d/mesh/load_mesh.h"

namespace ov9d {
namespace {

using test::mesh_data;

Mesh triangle_mesh(std::vector<Eigen::Vector3f> positions) {
    Mesh mesh;
    mesh.source = "synthetic";
    mesh.positions = std::move(positions);
    for (int i = 0; i + 2 < static_cast<int>(mesh.positions.size()); i += 3)
        mesh.triangles.emplace_back(i, i + 1, i + 2);
    mesh.triangle_materials.assign(mesh.triangles.size(), 0);
    mesh.materials.resize(1);
    return mesh;
}

TEST(Canonical, ScalesAndCentresWithoutRotating) {
    // A box from (1, 2, 3) to (3, 6, 11) in cm: 20 x 40 x 80 mm centred at (20, 40, 70) mm.
    Mesh mesh = triangle_mesh({{1, 2, 3}, {3, 2, 3}, {1, 6, 11}, {3, 6, 11}, {2, 4, 7}, {1, 6, 3}});
    const Model model = canonicalize(mesh, 10.0);
    EXPECT_TRUE(model.info.bbox_size_mm.isApprox(Eigen::Vector3d(20, 40, 80)));
    EXPECT_TRUE(model.info.bbox_min_mm.isApprox(Eigen::Vector3d(-10, -20, -40)));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Eigen::Vector3f expected = mesh.positions[i] * 10.0f - Eigen::Vector3f(20, 40, 70);
        EXPECT_TRUE(model.mesh.positions[i].isApprox(expected, 1e-6f) ||
                    (model.mesh.positions[i] - expected).norm() < 1e-5f)
            << i;
    }
    EXPECT_NEAR(model.info.diameter_mm, std::sqrt(20.0 * 20 + 40 * 40 + 80 * 80), 1e-9);
    EXPECT_EQ(model.mesh.triangles, mesh.triangles);
}

TEST(Canonical, EveryDataMeshIsCentred) {
    for (const char* file :
         {"fuze.obj", "Duck.glb", "CesiumMilkTruck.glb", "bunny.ply", "cylinder.stl", "torus.STL",
          "plate_holes.STL", "BoxTextured.glb", "teapot.stl"}) {
        SCOPED_TRACE(file);
        const Mesh mesh = load_mesh(mesh_data(file));
        Eigen::Vector3d min0, size0;
        bounding_box(mesh.positions, &min0, &size0);
        const Model model = canonicalize(mesh, 1000.0);
        Eigen::Vector3d min, size;
        bounding_box(model.mesh.positions, &min, &size);
        const double tol = 1e-5 * size.maxCoeff();
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(min[k] + 0.5 * size[k], 0.0, tol) << "centre " << k;
            EXPECT_NEAR(size[k], 1000.0 * size0[k], tol) << "size " << k;
            EXPECT_NEAR(model.info.bbox_min_mm[k], -0.5 * model.info.bbox_size_mm[k], 1e-12);
            EXPECT_NEAR(model.info.bbox_min_mm[k], min[k], tol);
        }
        // Moving and scaling scale the diameter (Diameter.* checks it against brute force).
        EXPECT_NEAR(model.info.diameter_mm, 1000.0 * diameter(mesh.positions),
                    1e-6 * model.info.diameter_mm);
    }
}

TEST(Canonical, FuzeModelsInfo) {
    const Model model = canonicalize(load_mesh(mesh_data("fuze.obj")), 1000.0);
    EXPECT_NEAR(model.info.bbox_size_mm.x(), 72.6, 0.1);
    EXPECT_NEAR(model.info.bbox_size_mm.y(), 73.5, 0.1);
    EXPECT_NEAR(model.info.bbox_size_mm.z(), 215.1, 0.1);
    EXPECT_NEAR(model.info.diameter_mm, 220.1, 0.1);
    EXPECT_TRUE(model.mesh.textured());  // canonicalisation keeps materials and textures
}

TEST(Canonical, RejectsBadScales) {
    for (double s : {0.0, -1.0, std::nan(""), double(INFINITY)}) {
        SCOPED_TRACE(s);
        EXPECT_THROW(canonicalize(triangle_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), s), Error);
    }
    // Metres times a huge factor overflows float.
    EXPECT_THROW(canonicalize(triangle_mesh({{0, 0, 0}, {1e30f, 0, 0}, {0, 1, 0}}), 1e12), Error);
}

TEST(Canonical, BoundingBoxOfNothingIsZero) {
    Eigen::Vector3d min, size;
    bounding_box({}, &min, &size);
    EXPECT_EQ(min, Eigen::Vector3d::Zero());
    EXPECT_EQ(size, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace ov9d
