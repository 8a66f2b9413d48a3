// Helpers for the physics tests: a seeded pose sampler and the measurements the tests assert on
// (penetration, support), made from the meshes alone, never from the physics under test.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ov9d/core/rng.h"
#include "ov9d/physics/placement.h"
#include "ov9d/physics/settle.h"
#include "reference_hull.h"
#include "test_meshes.h"

namespace ov9d::test {

// Uniform over the sphere of rotations (a normalised Gaussian quaternion). One draw a statement
// (a call's arguments have no evaluation order): z, y, x, w, the order the tests' scenes were
// first drawn in.
inline Mat3 uniform_rotation(Rng& rng) {
    const double z = rng.normal(), y = rng.normal(), x = rng.normal(), w = rng.normal();
    return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

// What the scene generator will do: uniform rotations, positions in ±300 × ±300 × [0, 600] mm
// above the floor's centre, from a generator keyed by (seed, Layout, body, attempt).
inline PoseSampler drop_box_sampler(std::uint64_t seed, double half_xy_mm = 300,
                                    double height_mm = 600) {
    return [=](int body, int attempt) {
        Rng rng(seed, RngPurpose::Layout, std::uint64_t(body), std::uint64_t(attempt));
        RigidTransform pose;
        pose.R = uniform_rotation(rng);
        const double z = rng.uniform(0, height_mm);
        const double y = rng.uniform(-half_xy_mm, half_xy_mm);
        const double x = rng.uniform(-half_xy_mm, half_xy_mm);
        pose.t = Vec3(x, y, z);
        return pose;
    };
}

// A body's mesh as the measurements see it: surface samples and its reference hull.
struct MeasuredBody {
    std::vector<Vec3> samples_model;
    std::vector<Vec3> vertices_model;
    std::vector<HalfSpace> hull_model;
};

inline MeasuredBody measured(const Mesh& mesh, std::uint64_t seed, int samples = 3000) {
    return {surface_samples(mesh, samples, seed), vertices_of(mesh),
            reference_hull(vertices_of(mesh))};
}

// The deepest any sample of body a lies inside the hull of body b (≤ 0: none inside).
inline double penetration(const MeasuredBody& a, const RigidTransform& world_from_a,
                          const MeasuredBody& b, const RigidTransform& world_from_b) {
    const RigidTransform b_from_a = world_from_b.inverse() * world_from_a;
    double deepest = -std::numeric_limits<double>::infinity();
    for (const Vec3& p : a.samples_model)
        deepest = std::max(deepest, depth_inside(b.hull_model, b_from_a * p));
    return deepest;
}

inline double lowest_z(const MeasuredBody& a, const RigidTransform& world_from_a) {
    double z = std::numeric_limits<double>::infinity();
    for (const Vec3& p : a.vertices_model) z = std::min(z, (world_from_a * p).z());
    return z;
}

}  // namespace ov9d::test
