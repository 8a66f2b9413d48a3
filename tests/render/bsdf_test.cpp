// The specular lobe's normal on a silhouette (specular_normal) and what it does to the lobe: a
// smooth-shaded coarse mesh's shading normal can face away from the viewer there, and a lobe
// turned about it would mirror the view into the surface.
#include <gtest/gtest.h>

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

TEST(SpecularNormal, AShadingNormalThatMirrorsAboveTheSurfaceIsKept) {
    const Vec3 ng = Vec3::UnitZ(), n = unit(0.2, 0, 1), wo = unit(0.3, 0.4, 1);
    EXPECT_EQ(specular_normal(n, ng, wo), n);
}

TEST(SpecularNormal, OnASilhouetteTheMirrorIsRaisedToTheClearanceKeepingItsHeading) {
    const Vec3 ng = Vec3::UnitZ();
    const Vec3 wo = unit(0.95, 0.2, 0.12);  // a grazing view
    const Vec3 n = unit(-0.45, 0, 0.9);     // interpolated normal tilted away: n·ωo < 0
    ASSERT_LT(n.dot(wo), 0);
    const Vec3 before = mirror(wo, n);
    ASSERT_LT(before.dot(ng), 0);  // the shading normal would mirror the view into the surface

    const Vec3 m = specular_normal(n, ng, wo);
    EXPECT_NEAR(m.norm(), 1.0, 1e-12);
    EXPECT_GT(m.dot(wo), 0);
    const Vec3 after = mirror(wo, m);
    const double clearance = std::min(0.9 * ng.dot(wo), 0.01);
    EXPECT_NEAR(after.dot(ng), clearance, 1e-12);
    // Same heading along the surface as the mirror image it replaces.
    const Vec2 heading_before = Vec2(before.x(), before.y()).normalized();
    const Vec2 heading_after = Vec2(after.x(), after.y()).normalized();
    EXPECT_NEAR(heading_before.dot(heading_after), 1.0, 1e-12);
}

TEST(SpecularNormal, AViewInTheGeometricSurfaceFallsBackToTheGeometricNormal) {
    const Vec3 ng = Vec3::UnitZ(), n = unit(-0.5, 0, 0.8), wo = unit(1, 0, 0);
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

}  // namespace
}  // namespace ov9d
