// Symmetry proposals against symmetries known exactly: procedural prisms, pyramids, cones,
// cylinders, boxes, cubes and spheres (also rotated off the model axes, and with 1% noise), and
// the real meshes of tests/data/meshes with the symmetries their README lists.
#include "ov9d/symmetry/symmetry_proposal.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <string>

#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"
#include "procedural_meshes.h"

namespace ov9d {
namespace {

using namespace symmetry_test;

constexpr double kDeg = M_PI / 180;

SymmetryProposal propose(const Mesh& mesh) {
    return propose_symmetries(mesh, diameter(mesh.positions), 7);
}

// The dihedral group of an n-fold axis along `axis` with 2-fold flips (n ≥ 2), or the cyclic
// one without them, every element but the identity.
std::vector<Mat3> expected_group(const Mat3& frame, int n, bool flips) {
    std::vector<Mat3> g;
    for (int k = 1; k < n; ++k) g.push_back(axis_angle(Vec3::UnitZ(), 2 * M_PI * k / n));
    if (flips)
        for (int k = 0; k < n; ++k)
            g.push_back(axis_angle(Vec3(std::cos(M_PI * k / n), std::sin(M_PI * k / n), 0), M_PI));
    for (Mat3& R : g) R = frame * R * frame.transpose();
    return g;
}

// The cube's 23 rotations other than the identity: signed permutation matrices, det +1.
std::vector<Mat3> cube_group(const Mat3& frame) {
    std::vector<Mat3> g;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms)
        for (int signs = 0; signs < 8; ++signs) {
            Mat3 R = Mat3::Zero();
            for (int i = 0; i < 3; ++i) R(i, p[i]) = (signs >> i & 1) ? -1 : 1;
            if (R.determinant() > 0 && !R.isIdentity()) g.push_back(frame * R * frame.transpose());
        }
    return g;
}

// The proposal lists exactly `expected` (each within `tolerance`), as BOP transforms about the
// centroid.
void expect_discrete(const SymmetryProposal& p, const std::vector<Mat3>& expected,
                     double tolerance) {
    ASSERT_EQ(p.symmetries_discrete.size(), expected.size());
    for (const Mat3& R : expected) {
        double nearest = M_PI;
        for (const RigidTransform& T : p.symmetries_discrete)
            nearest = std::min(nearest, rotation_angle(T.R.transpose() * R));
        EXPECT_LT(nearest, tolerance) << "rotation\n" << R;
    }
    for (const RigidTransform& T : p.symmetries_discrete)
        EXPECT_LT((T * p.centroid_mm - p.centroid_mm).norm(), 1e-6) << "moves the centroid";
}

void expect_continuous(const SymmetryProposal& p, const Vec3& axis, bool flip, double tolerance) {
    EXPECT_EQ(p.symmetry_class, SymmetryClass::Continuous);
    ASSERT_EQ(p.symmetries_continuous.size(), 1u);
    EXPECT_LT(std::acos(std::min(1.0, std::abs(p.symmetries_continuous[0].axis.dot(axis)))),
              tolerance);
    ASSERT_EQ(p.symmetries_discrete.size(), flip ? 1u : 0u);
    if (flip) {
        EXPECT_NEAR(rotation_angle(p.symmetries_discrete[0].R), M_PI, tolerance);
        EXPECT_LT(std::abs((p.symmetries_discrete[0].R * axis).dot(axis) + 1), 1e-3)
            << "a flip reverses the continuous axis";
    }
}

// A procedural shape and what it must give.
struct Shape {
    std::string name;
    Mesh mesh;
    SymmetryClass symmetry_class;
    int order = 0;       // discrete: n of the main axis (0: the cube's group)
    bool flips = false;  // 2-fold axes perpendicular to the main one
};

std::vector<Shape> shapes() {
    std::vector<Shape> s;
    for (int n = 3; n <= 8; ++n)
        s.push_back(
            {"prism " + std::to_string(n), prism(n, 40, 70), SymmetryClass::Discrete, n, true});
    for (int n = 3; n <= 6; ++n)
        s.push_back({"pyramid " + std::to_string(n), pyramid(n, 40, 70), SymmetryClass::Discrete, n,
                     false});
    s.push_back({"cone", pyramid(64, 40, 70), SymmetryClass::Continuous, 0, false});
    s.push_back({"cylinder", prism(64, 40, 70), SymmetryClass::Continuous, 0, true});
    s.push_back({"box", box(Vec3(40, 60, 90)), SymmetryClass::Discrete, 2, true});
    s.push_back({"cube", box(Vec3(50, 50, 50)), SymmetryClass::Discrete, 0, false});
    s.push_back({"sphere", sphere(50), SymmetryClass::Continuous, 0, false});
    return s;
}

// The group's size less the identity.
size_t discrete_count(const Shape& s) {
    if (s.symmetry_class != SymmetryClass::Discrete) return 0;
    return s.order == 0 ? 23 : (s.flips ? 2 * s.order : s.order) - 1;
}

SymmetryProposal expect_shape(const Shape& shape, const Mesh& mesh, const Mat3& frame,
                              double tolerance) {
    SCOPED_TRACE(shape.name);
    const SymmetryProposal p = propose(mesh);
    EXPECT_EQ(p.symmetry_class, shape.symmetry_class);
    if (shape.name == "sphere") {  // BOP lists axes: the model's three
        EXPECT_EQ(p.symmetries_continuous.size(), 3u);
        EXPECT_TRUE(p.symmetries_discrete.empty());
    } else if (shape.symmetry_class == SymmetryClass::Continuous) {
        expect_continuous(p, frame * Vec3::UnitZ(), shape.flips, tolerance);
    } else if (shape.order == 0) {
        expect_discrete(p, cube_group(frame), tolerance);
    } else {
        expect_discrete(p, expected_group(frame, shape.order, shape.flips), tolerance);
    }
    return p;
}

TEST(SymmetryProposal, FindsTheExactSymmetriesOfProceduralShapes) {
    for (const Shape& s : shapes()) {
        // Within the sampling's resolution: 2000 query points place an axis to about 0.2°.
        const SymmetryProposal p = expect_shape(s, s.mesh, Mat3::Identity(), 0.3 * kDeg);
        EXPECT_FALSE(p.approximate) << s.name;
        EXPECT_FALSE(p.texture_breaks) << s.name;
        for (const SymmetryAxisFinding& a : p.axes) {
            EXPECT_LT(a.score.shape, 0.001) << s.name;
        }
    }
}

TEST(SymmetryProposal, FindsThemOffTheModelAxesAfterARandomRotation) {
    int k = 0;
    for (const Shape& s : shapes()) {
        const Mat3 R = random_rotation(100 + k++);
        expect_shape(s, rotated(s.mesh, R), R, 0.5 * kDeg);
    }
}

TEST(SymmetryProposal, MarksTheSameClassesApproximateOnANoisyCopy) {
    int k = 0;
    for (const Shape& s : shapes()) {
        const Mesh noisy_mesh = noisy(s.mesh, 0.01, diameter(s.mesh.positions), 200 + k++);
        SCOPED_TRACE(s.name + ", 1% noise");
        const SymmetryProposal p = propose(noisy_mesh);
        EXPECT_EQ(p.symmetry_class, s.symmetry_class);
        EXPECT_TRUE(p.approximate);
        // The exact copy's group, found loosely.
        if (s.symmetry_class == SymmetryClass::Discrete) {
            EXPECT_EQ(p.symmetries_discrete.size(), discrete_count(s));
        }
    }
}

Model load(const std::string& file, double mm_per_unit = 0) {
    const std::string path = std::string(OV9D_TEST_DATA) + "/meshes/" + file;
    return mm_per_unit > 0 ? load_model(path, {mm_per_unit, "test"}) : load_model(path);
}

SymmetryProposal propose(const Model& m) {
    return propose_symmetries(m.mesh, m.info.diameter_mm, 7);
}

TEST(SymmetryProposal, FindsNoneForTheAsymmetricMeshes) {
    for (const std::string file : {"bunny.ply", "Duck.glb", "teapot.stl", "CesiumMilkTruck.glb"}) {
        const SymmetryProposal p = propose(load(file, file == "bunny.ply" ? 1000 : 0));
        EXPECT_EQ(p.symmetry_class, SymmetryClass::None) << file;
        EXPECT_TRUE(p.axes.empty()) << file;
        // Each came near something (the teapot's 180° about its lid's axis maps the body, not
        // the spout and handle), but not within the loose bound.
        EXPECT_GT(p.nearest_rejected.shape, ProposalSettings{}.approximate_shape) << file;
    }
}

TEST(SymmetryProposal, FindsTheSymmetriesTheMeshReadmeLists) {
    // cylinder.stl and torus.STL: continuous about z plus the 180° flips about x and y.
    for (const std::string file : {"cylinder.stl", "torus.STL"}) {
        SCOPED_TRACE(file);
        const SymmetryProposal p = propose(load(file));
        expect_continuous(p, Vec3::UnitZ(), true, 0.1 * kDeg);
        EXPECT_FALSE(p.approximate);
    }
    // plate_holes.STL: 180° about x, y and z.
    const SymmetryProposal plate = propose(load("plate_holes.STL"));
    EXPECT_EQ(plate.symmetry_class, SymmetryClass::Discrete);
    expect_discrete(plate, expected_group(Mat3::Identity(), 2, true), 0.1 * kDeg);
}

TEST(SymmetryProposal, ReportsAShapeSymmetryTheTextureBreaks) {
    // The scanned bottle: loosely continuous about z in shape, its printed label breaks it (and
    // OO3D-9D labels such bottles continuous, so the shape symmetry is what is proposed).
    const SymmetryProposal fuze = propose(load("fuze.obj", 1000));
    expect_continuous(fuze, Vec3::UnitZ(), false, 1 * kDeg);
    EXPECT_TRUE(fuze.approximate);
    EXPECT_TRUE(fuze.texture_breaks);
    // The textured cube: the cube's 24 rotations in shape, each face printed differently.
    const SymmetryProposal cube = propose(load("BoxTextured.glb"));
    expect_discrete(cube, cube_group(Mat3::Identity()), 0.3 * kDeg);
    EXPECT_FALSE(cube.approximate);
    EXPECT_TRUE(cube.texture_breaks);
    for (const SymmetryAxisFinding& a : cube.axes) EXPECT_TRUE(a.texture_breaks);
}

TEST(SymmetryProposal, IsTheSameForAnyThreadCount) {
    const Mesh mesh = rotated(box(Vec3(50, 50, 50)), random_rotation(5));
    SymmetryProposal one, two;
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        one = propose(mesh);
    }
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        two = propose(mesh);
    }
    ASSERT_EQ(one.symmetries_discrete.size(), two.symmetries_discrete.size());
    for (size_t i = 0; i < one.symmetries_discrete.size(); ++i)
        EXPECT_EQ(one.symmetries_discrete[i].R, two.symmetries_discrete[i].R);
    EXPECT_EQ(one.rotations_scored, two.rotations_scored);
}

}  // namespace
}  // namespace ov9d
