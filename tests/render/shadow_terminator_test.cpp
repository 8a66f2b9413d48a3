// Shadow rays leave smooth-shaded triangles from the curved surface their vertex normals
// describe: exact where the mesh is flat or concave, near the true sphere on a coarse sphere, and
// a coarse sphere's terminator band lit as its shading says, not self-shadowed.
#include "ov9d/render/shadow_terminator.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/path_tracer.h"
#include "ov9d/render/shape_bvh.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

constexpr double kThird = 1.0 / 3.0;
const double kCentroid[3] = {kThird, kThird, kThird};

Vec3 on_sphere(double r, double theta, double phi) {
    return r *
           Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
}

TEST(ShadowTerminator, AFlatTriangleKeepsThePoint) {
    const Vec3 corners[3] = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
    const Vec3 normals[3] = {Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
    const double b[3] = {0.2, 0.5, 0.3};
    const Vec3 p = 0.2 * corners[0] + 0.5 * corners[1] + 0.3 * corners[2];
    EXPECT_EQ(shadow_origin_on_smooth_surface(p, corners, normals, b, Vec3::UnitZ()), p);
    // Seen from below, the normals are turned down with the geometric one: still flat.
    EXPECT_EQ(shadow_origin_on_smooth_surface(p, corners, normals, b, -Vec3::UnitZ()), p);
}

// A facet spanning 30° of a sphere of radius r, its radial vertex normals, its centroid and its
// outward geometric normal.
struct SphereFacet {
    Vec3 corners[3], normals[3], centroid, ng;
};

SphereFacet sphere_facet(double r) {
    const double a = M_PI / 6;
    SphereFacet f{
        {on_sphere(r, 1.2, 0), on_sphere(r, 1.2, a), on_sphere(r, 1.2 + a, 0)}, {}, {}, {}};
    for (int i = 0; i < 3; ++i) f.normals[i] = f.corners[i] / r;
    f.centroid = (f.corners[0] + f.corners[1] + f.corners[2]) / 3.0;
    f.ng = (f.corners[2] - f.corners[0]).cross(f.corners[1] - f.corners[0]).normalized();
    return f;
}

TEST(ShadowTerminator, ACoarseSpheresFacetIsLiftedOntoTheSphere) {
    // Its centroid lies 3 mm inside a 100 mm sphere.
    const double r = 100;
    const SphereFacet f = sphere_facet(r);
    const Vec3& p = f.centroid;
    const Vec3& ng = f.ng;
    ASSERT_GT(ng.dot(p), 0.0);  // outwards
    const Vec3 lifted = shadow_origin_on_smooth_surface(p, f.corners, f.normals, kCentroid, ng);
    const double inside_before = r - p.norm(), inside_after = r - lifted.norm();
    EXPECT_GT(inside_before, 2.0);
    EXPECT_LT(std::abs(inside_after), 0.3 * inside_before) << inside_before;
    // Outwards only: along the facet's normal side.
    EXPECT_GT((lifted - p).dot(ng), 0.0);
}

TEST(ShadowTerminator, FromInsideTheSphereTheSurfaceIsConcaveAndThePointStays) {
    const SphereFacet f = sphere_facet(100);
    EXPECT_EQ(shadow_origin_on_smooth_surface(f.centroid, f.corners, f.normals, kCentroid, -f.ng),
              f.centroid);
}

TEST(ShadowTerminator, AShadowRayBackThroughItsFacetStartsWhereItCrossesIt) {
    // The facet is z = 0 around p; the origin lifted 1 mm. Light 0.1 rad below the facet's plane
    // (which the shading normal faces): the ray starts on the plane, 1/tan(0.1) mm on.
    const Vec3 p(3, 4, 0), lifted(3, 4, 1), ng = Vec3::UnitZ();
    const Vec3 below = Vec3(std::cos(0.1), 0, -std::sin(0.1));
    const Vec3 start = shadow_ray_start(p, lifted, ng, below);
    EXPECT_NEAR(start.z(), 0.0, 1e-12);
    EXPECT_NEAR((start - lifted).norm(), 1.0 / std::sin(0.1), 1e-9);
    EXPECT_NEAR((start - lifted).normalized().dot(below), 1.0, 1e-12);
    // Light above the facet, or an origin not lifted: where it was.
    EXPECT_EQ(shadow_ray_start(p, lifted, ng, Vec3(0.6, 0, 0.8)), lifted);
    EXPECT_EQ(shadow_ray_start(p, p, ng, below), p);
    // Seen from the other side (ng flipped, lifted the other way) the same holds.
    const Vec3 lifted_below(3, 4, -1), above = Vec3(std::cos(0.1), 0, std::sin(0.1));
    EXPECT_NEAR(shadow_ray_start(p, lifted_below, -ng, above).z(), 0.0, 1e-12);
}

// A coarse white Lambert sphere (45° facets, radial vertex normals) lit from the camera's +x by
// a distant point light, direct light only. Returns, over the pixels whose true-sphere normal
// n has n·L in [0.05, 0.3] (the band the facets' own normals turn away from the light), the
// rendered radiance's mean over n·L's mean, and the share of those pixels left dark (below a
// quarter of n·L).
struct TerminatorBand {
    double mean_ratio = 0, dark_share = 0;
    int pixels = 0;
};

TerminatorBand render_terminator_band() {
    EmbreeDevice device;
    Mesh sphere = test::uv_sphere_mesh(100, 8, 8, /*smooth=*/true);
    sphere.materials[0].specular_weight = 0.0f;
    sphere.materials[0].base_color_factor = Eigen::Vector4f(1, 1, 1, 1);
    ShapeBvh shape(device, sphere);
    const Vec3 centre(0, 0, 500);
    // Rotated about the view axis so no facet edge lines up with the terminator by symmetry.
    FrameScene scene(device,
                     {{&shape, {axis_angle(Vec3(0.3, 1, 0.2).normalized(), 0.4), centre}, false}});
    const double d = 5000;  // light distance: I = π d² makes the radiance n·L
    const std::vector<PointLight> points{{centre + Vec3(d, 0, 0), Rgb::Constant(M_PI * d * d)}};
    const Environment black;
    const LightSet lights(scene, points, black);
    const Camera cam = test::small_camera();
    RenderSettings settings;
    settings.spp = 16;
    settings.max_depth = 2;  // direct light only
    const RgbImage img = render_rgb(scene, cam, lights, black, Background{}, settings);

    TerminatorBand band;
    double sum_rendered = 0, sum_cos = 0;
    int dark = 0;
    for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x) {
            const Vec3 dir = camera_ray_dir(cam, x + 0.5, y + 0.5).normalized();
            const double t = test::ray_sphere(Vec3::Zero(), dir, centre, 100);
            if (t < 0) continue;
            const Vec3 n = (t * dir - centre) / 100;
            if (n.x() < 0.05 || n.x() > 0.3 || std::abs(n.y()) > 0.6) continue;
            const double rendered = img.linear[size_t(y) * cam.width + x].mean();
            sum_rendered += rendered;
            sum_cos += n.x();
            dark += rendered < 0.25 * n.x();
            ++band.pixels;
        }
    band.mean_ratio = sum_rendered / sum_cos;
    band.dark_share = double(dark) / band.pixels;
    return band;
}

TEST(ShadowTerminator, ACoarseSpheresTerminatorBandIsLitAsItsShadingSays) {
    const TerminatorBand band = render_terminator_band();
    ASSERT_GT(band.pixels, 200);
    // Without the lifted origin, 7% of this band is dark (checked); refusing light from below
    // the facet darkens part of it too.
    EXPECT_LT(band.dark_share, 0.005);
    EXPECT_NEAR(band.mean_ratio, 1.0, 0.1);
}

}  // namespace
}  // namespace ov9d
