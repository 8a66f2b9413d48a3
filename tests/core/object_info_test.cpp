#include "ov9d/core/object_info.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

RigidTransform flip_about_x() {
    RigidTransform T;
    T.R = Vec3(1, -1, -1).asDiagonal();
    return T;
}

TEST(SymmetryExpansion, NoSymmetryIsIdentityOnly) {
    ObjectInfo info;
    auto syms = symmetry_transformations(info, 0.01);
    ASSERT_EQ(syms.size(), 1u);
    EXPECT_EQ(syms[0].R, Mat3::Identity());
    EXPECT_EQ(syms[0].t, Vec3::Zero());
    EXPECT_EQ(info.symmetry_class(), SymmetryClass::None);
}

TEST(SymmetryExpansion, OneDiscreteGivesTwo) {
    ObjectInfo info;
    RigidTransform flip = flip_about_x();
    flip.t = Vec3(0, 4, 0);  // a flip about an axis off the origin has a translation (mm)
    info.symmetries_discrete.push_back(flip);
    auto syms = symmetry_transformations(info, 0.01);
    ASSERT_EQ(syms.size(), 2u);
    EXPECT_EQ(syms[0].R, Mat3::Identity());
    EXPECT_EQ(syms[1].R, flip.R);
    EXPECT_EQ(syms[1].t, Vec3(0, 4, 0));
    EXPECT_EQ(info.symmetry_class(), SymmetryClass::Discrete);
}

TEST(SymmetryExpansion, ContinuousAtStep001Gives315RotationsAboutTheAxis) {
    ObjectInfo info;
    info.symmetries_continuous.push_back({Vec3(0, 0, 1), Vec3(0, 0, 0)});
    auto syms = symmetry_transformations(info, 0.01);
    // ceil(π / 0.01) = ceil(314.159…) = 315 steps of 2π/315.
    ASSERT_EQ(syms.size(), 315u);
    EXPECT_EQ(info.symmetry_class(), SymmetryClass::Continuous);
    const double step = 2.0 * M_PI / 315.0;
    EXPECT_NEAR((syms[0].R - Mat3::Identity()).norm(), 0, 1e-15);
    // The 100th rotation turns x by 100·step about z: (cos, sin, 0).
    Vec3 x = syms[100].R * Vec3::UnitX();
    EXPECT_NEAR(x.x(), std::cos(100 * step), 1e-12);
    EXPECT_NEAR(x.y(), std::sin(100 * step), 1e-12);
    EXPECT_NEAR(x.z(), 0.0, 1e-12);
    // Rotations about z fix the z axis.
    for (const auto& s : syms) EXPECT_NEAR((s.R * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 0, 1e-12);
}

TEST(SymmetryExpansion, OffsetAxisKeepsTheAxisPointsFixed) {
    ObjectInfo info;
    info.symmetries_continuous.push_back({Vec3(0, 1, 0), Vec3(10, 0, -5)});
    auto syms = symmetry_transformations(info, 0.5);
    // ceil(π / 0.5) = 7.
    ASSERT_EQ(syms.size(), 7u);
    for (const auto& s : syms) {
        // Points on the axis line (10, y, -5) are fixed; t = o − R o.
        Vec3 on_axis(10, 33, -5);
        EXPECT_NEAR((s * on_axis - on_axis).norm(), 0, 1e-12);
    }
    // Quarter-ish turn moves a point off the axis.
    EXPECT_GT((syms[2] * Vec3(20, 0, -5) - Vec3(20, 0, -5)).norm(), 1.0);
}

TEST(SymmetryExpansion, ContinuousPlusDiscreteGives630AsContinuousAfterDiscrete) {
    ObjectInfo info;
    info.symmetries_continuous.push_back({Vec3(0, 0, 1), Vec3(0, 0, 0)});
    info.symmetries_discrete.push_back(flip_about_x());
    auto syms = symmetry_transformations(info, 0.01);
    ASSERT_EQ(syms.size(), 630u);
    const double step = 2.0 * M_PI / 315.0;
    // Second block: continuous_i ∘ flip. Element 315 + 3 = rot_z(3·step) · flip_x.
    Mat3 expected = axis_angle(Vec3::UnitZ(), 3 * step) * flip_about_x().R;
    EXPECT_NEAR((syms[318].R - expected).norm(), 0, 1e-12);
    // Every element flips z in the second block and keeps it in the first.
    EXPECT_NEAR((syms[10].R * Vec3::UnitZ()).z(), 1.0, 1e-12);
    EXPECT_NEAR((syms[400].R * Vec3::UnitZ()).z(), -1.0, 1e-12);
    EXPECT_EQ(info.symmetry_class(), SymmetryClass::Continuous);
}

TEST(SymmetryExpansion, RejectsNonPositiveStep) {
    ObjectInfo info;
    EXPECT_THROW(symmetry_transformations(info, 0.0), Error);
    EXPECT_THROW(symmetry_transformations(info, -1.0), Error);
    EXPECT_THROW(symmetry_transformations(info, std::nan("")), Error);
}

TEST(SymmetryClassNames, RoundTrip) {
    for (auto c : {SymmetryClass::None, SymmetryClass::Discrete, SymmetryClass::Continuous}) {
        EXPECT_EQ(parse_symmetry_class(symmetry_class_name(c)), c);
        EXPECT_EQ(parse_symmetry_class(symmetry_class_short_name(c)), c);
    }
    try {
        parse_symmetry_class("spherical");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("spherical"), std::string::npos);
    }
}

TEST(ObjectInfo, DiagonalIsBoxSizeNorm) {
    ObjectInfo info;
    info.bbox_size_mm = Vec3(30, 40, 120);
    EXPECT_DOUBLE_EQ(info.diagonal_mm(), 130.0);
}

}  // namespace
}  // namespace ov9d
