// The lobes' normals on a silhouette (specular_normal, reflection_normal) and what they do: a
// smooth-shaded coarse mesh's shading normal can face away from the viewer there, and a lobe
// turned about it would mirror the view into the surface.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

#include "ov9d/render/bsdf.h"

namespace ov9d {
namespace {

Vec3 mirror(const Vec3& w, const Vec3& n) {
    return 2.0 * n.dot(w) * n - w;
}

Vec3 unit(double x, double y, double z) {
    return Vec3(x, y, z).normalized();
}

TEST(ReflectionNormal, AShadingNormalThatMirrorsAboveTheSurfaceIsKept) {
    const Vec3 ng = Vec3::UnitZ(), n = unit(0.2, 0, 1), wo = unit(0.3, 0.4, 1);
    EXPECT_EQ(reflection_normal(n, ng, wo), n);
    EXPECT_EQ(specular_normal(n, ng, wo), n);
}

TEST(SpecularNormal, OnASilhouetteTheMirrorIsRaisedToTheClearanceKeepingItsHeading) {
    const Vec3 ng = Vec3::UnitZ();
    const Vec3 wo = unit(0.95, 0.2, 0.12);  // a grazing view
    const Vec3 n = unit(-0.45, 0, 0.9);     // interpolated normal tilted away: n·ωo < 0
    const Vec3 before = mirror(wo, n);
    ASSERT_LT(before.dot(ng), 0);  // the shading normal would mirror the view into the surface
    const Vec3 m = specular_normal(n, ng, wo);
    EXPECT_NEAR(m.norm(), 1.0, 1e-12);
    EXPECT_GT(m.dot(wo), 0);
    const Vec3 after = mirror(wo, m);
    EXPECT_NEAR(after.dot(ng), std::min(0.9 * ng.dot(wo), 0.01), 1e-12);
    // Same heading along the surface as the mirror image it replaces.
    const Vec2 heading_before = Vec2(before.x(), before.y()).normalized();
    const Vec2 heading_after = Vec2(after.x(), after.y()).normalized();
    EXPECT_NEAR(heading_before.dot(heading_after), 1.0, 1e-12);
}

TEST(ReflectionNormal, OnASilhouetteTheNormalTiltsTowardsTheFacetUntilTheMirrorClearsIt) {
    const Vec3 ng = Vec3::UnitZ();
    const Vec3 wo = unit(0.95, 0.2, 0.12);  // a grazing view
    const Vec3 n = unit(-0.45, 0, 0.9);     // interpolated normal tilted away: n·ωo < 0
    ASSERT_LT(n.dot(wo), 0);
    // The shading normal would mirror the view into the surface.
    ASSERT_LT(mirror(wo, n).dot(ng), 0);

    const Vec3 m = reflection_normal(n, ng, wo);
    EXPECT_NEAR(m.norm(), 1.0, 1e-12);
    EXPECT_GT(m.dot(wo), 0);
    const double clearance = std::min(0.9 * ng.dot(wo), 0.01);
    EXPECT_NEAR(mirror(wo, m).dot(ng), clearance, 1e-12);
    // In the plane of n and ng, on n's side of ng, and nearer ng than n is.
    EXPECT_NEAR(m.dot(n.cross(ng).normalized()), 0.0, 1e-12);
    EXPECT_LT(m.x(), 0);
    EXPECT_GT(m.dot(ng), n.dot(ng));
    // The smallest such tilt: a little less and the mirror dips below the clearance.
    const double angle = std::acos(std::clamp(m.dot(n), -1.0, 1.0));
    const Vec3 short_of_m = Eigen::AngleAxisd(0.999 * angle, n.cross(ng).normalized()) * n;
    EXPECT_LT(mirror(wo, short_of_m).dot(ng), clearance);
    EXPECT_NEAR((Eigen::AngleAxisd(angle, n.cross(ng).normalized()) * n - m).norm(), 0.0, 1e-9);
}

TEST(ReflectionNormal, AViewInTheGeometricSurfaceFallsBackToTheGeometricNormal) {
    const Vec3 ng = Vec3::UnitZ(), n = unit(-0.5, 0, 0.8), wo = unit(1, 0, 0);
    EXPECT_EQ(reflection_normal(n, ng, wo), ng);
    EXPECT_EQ(specular_normal(n, ng, wo), ng);
}

// A glossy lobe seen on a silhouette: before the adjustment most of its samples left below
// the geometric surface (rejected: the path ended) and the rest carried almost nothing.
TEST(Bsdf, AGlossyLobeOnASilhouetteReflectsAlongTheSurface) {
    BsdfParams p;
    p.base_color = Rgb(0.6f, 0.3f, 0.2f);
    p.roughness = 0.2f;
    p.f0 = gltf_f0(p.base_color, 0);
    const Vec3 ng = Vec3::UnitZ(), n = unit(-0.45, 0, 0.9), wo = unit(0.95, 0.2, 0.12);
    const Bsdf bsdf(p, n, ng, wo);
    std::mt19937_64 engine(7);
    auto u = [&] { return double(engine() >> 11) * 0x1.0p-53; };
    const int n_samples = 20000;
    int accepted = 0;
    double mean_weight = 0;
    for (int i = 0; i < n_samples; ++i) {
        BsdfSample s;
        const double u_lobe = 0.0;  // the specular lobe
        const double u1 = u(), u2 = u();
        if (!bsdf.sample(u_lobe, Vec2(u1, u2), &s)) continue;
        ++accepted;
        EXPECT_GT(s.wi.dot(ng), 0);
        EXPECT_GT(s.pdf, 0);
        mean_weight += luminance(s.weight);
    }
    mean_weight /= n_samples;
    // VNDF sampling about a normal ωo sees: reflections leave above that normal's horizon
    // except the shadowed tail, and near the raised mirror direction they stay above the surface.
    EXPECT_GT(accepted, 0.6 * n_samples);
    // F → 1 at this view: the lobe returns most of what arrives (albedo of a rough GGX ≤ 1),
    // and never more.
    EXPECT_GT(mean_weight, 0.3);
    EXPECT_LE(mean_weight, 1.0 + 1e-9);
}

// The share is 1 where light meets the true normal at least as squarely as the tilted one
// predicts, 0 from where it leaves the true normal's hemisphere, and g + g² − g³ between.
TEST(BumpShadowing, FallsSmoothlyFromFullLightToNoneAsTheTrueNormalTurnsAway) {
    const Vec3 n = Vec3::UnitZ();
    const Vec3 m = unit(0.6, 0, 0.8);                        // the tilted normal, n·m = 0.8
    EXPECT_EQ(bump_shadowing(n, m, n), 1.0);                 // g = 1 / (0.8 · 0.8) > 1
    EXPECT_EQ(bump_shadowing(n, m, unit(1, 0, -0.1)), 0.0);  // below n's horizon
    // Between: g = (n·ωi) / ((m·ωi)(n·m)) = 0.25 / (0.8 · 0.8).
    const Vec3 wi = unit(1, 0, 0.25);
    const double g = 0.25 / 0.64;
    EXPECT_NEAR(bump_shadowing(n, m, wi), g + g * g - g * g * g, 1e-12);
    // No step anywhere from grazing n to along it, g = 1 included.
    const Vec3 w1 = unit(1, 0, 1e-3);
    double previous = bump_shadowing(n, m, w1);
    for (double t = 0; t <= 1.0; t += 1e-3) {
        const Vec3 w = (w1 * (1 - t) + n * t).normalized();
        const double share = bump_shadowing(n, m, w);
        EXPECT_LE(std::abs(share - previous), 0.01);
        previous = share;
    }
}

// The diffuse lobe on the same silhouette: the viewer sees the shading normal from behind
// (n·ωo = −0.32); the lobe turns about the raised normal, which it sees from the front, as
// Cycles 3.x's diffuse closure does. Its directions stay above the facet and weigh f · cos about
// that normal.
TEST(Bsdf, ADiffuseLobeOnASilhouetteTurnsToFaceTheViewer) {
    BsdfParams p;
    p.base_color = Rgb(0.5f, 0.5f, 0.5f);
    p.specular_weight = 0;  // Lambert alone
    const Vec3 ng = Vec3::UnitZ(), n = unit(-0.45, 0, 0.9), wo = unit(0.95, 0.2, 0.12);
    const Bsdf bsdf(p, n, ng, wo);
    const Vec3 m = reflection_normal(n, ng, wo);
    EXPECT_NEAR(bsdf.normal().dot(m), 1.0, 1e-12);
    EXPECT_GT(m.dot(wo), 0);
    // f · cos for light along the facet's normal: (albedo / π) · cos about the raised normal,
    // weighed by the bump-shadowing share the shading normal leaves it.
    EXPECT_NEAR(bsdf.eval(ng).x(), 0.5 / M_PI * m.dot(ng) * bump_shadowing(n, m, ng), 1e-6);
    EXPECT_GT(std::abs(m.dot(ng) - n.dot(ng)), 0.04);  // and so not about the shading normal

    std::mt19937_64 engine(11);
    auto u = [&] { return double(engine() >> 11) * 0x1.0p-53; };
    const int n_samples = 20000;
    int accepted = 0;
    for (int i = 0; i < n_samples; ++i) {
        BsdfSample s;
        const double u1 = u(), u2 = u();
        if (!bsdf.sample(1.0, Vec2(u1, u2), &s)) continue;
        ++accepted;
        EXPECT_GT(s.wi.dot(ng), 0);
        EXPECT_NEAR(s.weight.x() * s.pdf, 0.5 / M_PI * s.wi.dot(m) * bump_shadowing(n, m, s.wi),
                    1e-6);
    }
    EXPECT_GT(accepted, 0.9 * n_samples);
}

// A surface without a specular lobe sends every BSDF sample to its Lambert lobe: cosine
// sampling, so each sample's weight is the albedo exactly. (A 5% floor on the lobe choice once
// sent some to the empty GGX lobe, and the mixed density pulled every weight off the albedo.)
TEST(Bsdf, ALobeThatReflectsNothingTakesNoSamples) {
    BsdfParams p;
    p.base_color = Rgb(0.6f, 0.3f, 0.2f);
    p.specular_weight = 0;
    const Vec3 ng = Vec3::UnitZ(), n = unit(0.1, 0, 1), wo = unit(0.3, 0.2, 1);
    const Bsdf bsdf(p, n, ng, wo);
    std::mt19937_64 engine(3);
    auto u = [&] { return double(engine() >> 11) * 0x1.0p-53; };
    for (int i = 0; i < 2000; ++i) {
        BsdfSample s;
        const double u_lobe = u(), u1 = u(), u2 = u();
        if (!bsdf.sample(u_lobe, Vec2(u1, u2), &s)) continue;  // below the facet
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(s.weight[c], p.base_color[c], 1e-5) << i;
        ASSERT_NEAR(s.pdf, s.wi.dot(bsdf.normal()) / M_PI, 1e-9);
    }
}

}  // namespace
}  // namespace ov9d
