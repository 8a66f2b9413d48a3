#include <chrono>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mesh_test_util.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"

namespace ov9d {
namespace {

using Cloud = std::vector<Eigen::Vector3f>;

Cloud random_cloud(std::size_t n, unsigned seed, const std::string& shape) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> gauss;
    std::uniform_real_distribution<float> uniform(-1, 1);
    Cloud cloud;
    while (cloud.size() < n) {
        Eigen::Vector3f p(uniform(rng), uniform(rng), uniform(rng));
        if (shape == "cube") {
            cloud.push_back(p);
        } else if (shape == "ball") {
            if (p.norm() <= 1) cloud.push_back(p);
        } else if (shape == "sphere") {  // every point on the hull: the hard case
            Eigen::Vector3f g(gauss(rng), gauss(rng), gauss(rng));
            cloud.push_back(g.normalized());
        } else if (shape == "ellipsoid") {
            Eigen::Vector3f g(gauss(rng), gauss(rng), gauss(rng));
            cloud.push_back(g.normalized().cwiseProduct(Eigen::Vector3f(3, 2, 1)));
        } else if (shape == "plate") {  // flat: no 3D hull
            cloud.emplace_back(p.x() * 100, p.y() * 50, 2.5f);
        } else if (shape == "tilted_plate") {
            const Eigen::Vector3f a(1, 2, 3), b(-2, 1, 0.5f);
            cloud.push_back(p.x() * a + p.y() * b + Eigen::Vector3f(7, 8, 9));
        } else if (shape == "line") {
            cloud.push_back(Eigen::Vector3f(1, 2, 3) * p.x() + Eigen::Vector3f(4, 5, 6));
        }
    }
    return cloud;
}

TEST(Diameter, EqualsBruteForceOnRandomClouds) {
    for (const char* shape :
         {"cube", "ball", "sphere", "ellipsoid", "plate", "tilted_plate", "line"}) {
        // Past 2000 points the hull and the pair search take over from plain pairs.
        for (std::size_t n : {2u, 3u, 4u, 10u, 500u, 2500u, 6000u}) {
            for (unsigned seed : {1u, 2u}) {
                SCOPED_TRACE(std::string(shape) + " n=" + std::to_string(n) +
                             " seed=" + std::to_string(seed));
                const Cloud cloud = random_cloud(n, seed, shape);
                const double expected = test::brute_force_diameter(cloud);
                EXPECT_NEAR(diameter(cloud), expected, 1e-12 * expected);
            }
        }
    }
}

TEST(Diameter, DegenerateSets) {
    EXPECT_EQ(diameter({}), 0.0);
    EXPECT_EQ(diameter({{1, 2, 3}}), 0.0);
    EXPECT_DOUBLE_EQ(diameter({{0, 0, 0}, {3, 4, 0}}), 5.0);
    EXPECT_DOUBLE_EQ(diameter({{0, 0, 0}, {3, 0, 0}, {0, 4, 0}}), 5.0);  // a single triangle
    EXPECT_EQ(diameter(Cloud(5000, Eigen::Vector3f(1, 1, 1))), 0.0);     // one point, many times
    // Many copies of a few points, more than the brute-force threshold.
    Cloud repeated;
    for (int i = 0; i < 3000; ++i) repeated.push_back(Eigen::Vector3f(i % 3, 0, (i % 3) * 2));
    EXPECT_DOUBLE_EQ(diameter(repeated), std::sqrt(4.0 + 16.0));
}

TEST(Diameter, EqualsBruteForceOnDataMeshes) {
    for (const char* file :
         {"fuze.obj", "Duck.glb", "CesiumMilkTruck.glb", "bunny.ply", "cylinder.stl", "torus.STL",
          "plate_holes.STL", "BoxTextured.glb", "teapot.stl"}) {
        SCOPED_TRACE(file);
        const Mesh mesh = load_mesh(test::mesh_data(file));
        const double expected = test::brute_force_diameter(mesh.positions);
        EXPECT_NEAR(diameter(mesh.positions), expected, 1e-12 * expected);
    }
    // A known value: the cylinder (radius 1, height 8) from rim to opposite rim.
    EXPECT_NEAR(diameter(load_mesh(test::mesh_data("cylinder.stl")).positions),
                std::sqrt(4.0 + 64.0), 1e-5);
}

TEST(Diameter, MillionPointCloudFinishes) {
    // A lumpy ball of 1M points with two known extremes planted: the diameter is exactly the
    // distance between them.
    std::mt19937 rng(7);
    std::normal_distribution<float> gauss;
    std::uniform_real_distribution<float> uniform(0, 1);
    Cloud cloud;
    cloud.reserve(1000002);
    for (int i = 0; i < 1000000; ++i) {
        const Eigen::Vector3f d = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
        const float r = 100.0f * std::cbrt(uniform(rng)) * (1.0f + 0.05f * std::sin(5 * d.x()));
        cloud.push_back(r * d);
    }
    cloud.emplace_back(-120, 3, 4);
    cloud.emplace_back(121, -3, -4);
    const auto start = std::chrono::steady_clock::now();
    const double d = diameter(cloud);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_NEAR(d, std::sqrt(241.0 * 241 + 36 + 64), 1e-9);
    EXPECT_LT(seconds, 60.0);
    RecordProperty("seconds", std::to_string(seconds));
    std::printf("diameter of 1M points: %.3f s\n", seconds);
}

TEST(Diameter, ScanLikeSurfaceWithManyHullVertices) {
    // 200k points on an ellipsoid surface: nearly all are hull vertices, so the pair search
    // must prune instead of comparing 2e10 pairs. The diameter is the major axis, 2 * 3.
    Cloud cloud = random_cloud(200000, 3, "ellipsoid");
    cloud.emplace_back(3, 0, 0);
    cloud.emplace_back(-3, 0, 0);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_NEAR(diameter(cloud), 6.0, 1e-6);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 60.0);
    std::printf("diameter of a 200k-point ellipsoid surface: %.3f s\n", seconds);
}

}  // namespace
}  // namespace ov9d
