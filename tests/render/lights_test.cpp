// Lights against closed forms: a rectangle's and a point light's irradiance on a Lambert plane,
// and the environment's importance sampling density.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "ov9d/core/error.h"
#include "ov9d/core/rng.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/environment.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/path_tracer.h"
#include "ov9d/render/shape_bvh.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

// Irradiance from a uniform Lambertian rectangle of radiance L at a point under one of its
// corners, facing it, at height h, with sides a and b (the classic form factor).
double corner_irradiance(double L, double a, double b, double h) {
    const double ra = std::sqrt(a * a + h * h), rb = std::sqrt(b * b + h * h);
    return 0.5 * L * (a / ra * std::atan(b / ra) + b / rb * std::atan(a / rb));
}

// A white Lambert floor (z = 0 in its model frame) seen from above; returns the linear radiance
// of the centre pixel and the camera-frame point it sees.
struct FloorShot {
    Rgb centre;
    Vec3 p_cam;
};

FloorShot shoot_floor(const std::vector<RectLight>& rects, const std::vector<PointLight>& points,
                      int spp, const Mesh* emitter = nullptr,
                      const RigidTransform& cam_from_emitter = {},
                      const Environment& environment = Environment(), float clamp_indirect = 0.0f,
                      int max_depth = 2) {
    EmbreeDevice device;
    Mesh floor = test::square_mesh(4000);
    floor.materials[0].specular_weight = 0.0f;  // Lambert only
    floor.materials[0].base_color_factor = Eigen::Vector4f(1, 1, 1, 1);
    ShapeBvh shape(device, floor);
    // Camera looks straight at the floor 1000 mm away; the floor's normal faces the camera.
    const RigidTransform cam_from_floor{axis_angle(Vec3::UnitX(), M_PI), Vec3(0, 0, 1000)};
    std::vector<RenderInstance> instances{{&shape, cam_from_floor, false}};
    std::optional<ShapeBvh> emitter_shape;
    if (emitter) {
        emitter_shape.emplace(device, *emitter);
        instances.push_back({&*emitter_shape, cam_from_emitter, true});
    }
    FrameScene scene(device, instances, rects);
    const LightSet lights(scene, points, environment);
    Camera cam = test::small_camera(33, 33);
    cam.K << 300, 0, 16.5, 0, 300, 16.5, 0, 0, 1;
    RenderSettings settings;
    settings.spp = spp;
    settings.max_depth = max_depth;  // 2 or 3: direct light only, the floor cannot see itself
    settings.clamp_indirect = clamp_indirect;
    RgbImage img = render_rgb(scene, cam, lights, environment, Background{}, settings);
    return {img.linear[16 * 33 + 16], Vec3(0, 0, 1000)};
}

// A 400 × 600 mm light of radiance 2, 300 mm in front of the floor, off to the side so it does
// not hide the centre pixel: x in [100, 500], y in [−300, 300], facing the floor (edge_u × edge_v
// = +z, away from the camera).
RectLight side_light() {
    RectLight light;
    light.corner = Vec3(100, -300, 700);
    light.edge_u = Vec3(400, 0, 0);
    light.edge_v = Vec3(0, 600, 0);
    light.radiance = Rgb(2, 2, 2);
    return light;
}

// Its irradiance at the floor point (0, 0, 1000), height h = 300, by superposition of corner
// rectangles: [0,500]×[−300,300] minus [0,100]×[−300,300].
double side_light_irradiance() {
    const double h = 300, L = 2;
    return 2 * corner_irradiance(L, 500, 300, h) - 2 * corner_irradiance(L, 100, 300, h);
}

// The same rectangle as an emissive mesh (two triangles) of radiance L, for an instance at
// (0, 0, 700).
Mesh side_panel(float L) {
    Mesh panel = test::square_mesh(1.0);
    panel.positions = {{100, -300, 0}, {500, -300, 0}, {500, 300, 0}, {100, 300, 0}};
    panel.materials[0].emission = Eigen::Vector3f(L, L, L);
    panel.materials[0].base_color_factor = Eigen::Vector4f(0, 0, 0, 1);
    return panel;
}

TEST(Lights, RectangleIrradianceOnALambertFloorIsTheFormFactor) {
    FloorShot shot = shoot_floor({side_light()}, {}, 256);
    const double E = side_light_irradiance();
    const double expected = E / M_PI;  // Lambert, albedo 1
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(shot.centre[c], expected, 0.02 * expected) << c;
}

// At a path's last vertex that gathers light a Lambert surface under lamps takes its light sample
// at full weight and traces no BSDF sample (path_tracer.cpp, light_sampling_alone). With
// max_depth 2 the floor's vertex is that last one; with 3 it weighs its light sample against a
// BSDF sample by MIS. Both must give the form factor, and they must differ in their bits, or
// the floor took the same strategy twice.
TEST(Lights, TheLastVertexsLightSampleAloneGivesWhatMisGives) {
    const double expected = side_light_irradiance() / M_PI;
    const FloorShot alone = shoot_floor({side_light()}, {}, 256, nullptr, {}, Environment(), 0, 2);
    const FloorShot mis = shoot_floor({side_light()}, {}, 256, nullptr, {}, Environment(), 0, 3);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(alone.centre[c], expected, 0.02 * expected) << c;
        EXPECT_NEAR(mis.centre[c], expected, 0.02 * expected) << c;
    }
    EXPECT_NE(alone.centre, mis.centre);
    const Mesh panel = side_panel(2.0f);
    const RigidTransform cam_from_panel{Mat3::Identity(), Vec3(0, 0, 700)};
    const FloorShot mesh_alone =
        shoot_floor({}, {}, 256, &panel, cam_from_panel, Environment(), 0, 2);
    const FloorShot mesh_mis =
        shoot_floor({}, {}, 256, &panel, cam_from_panel, Environment(), 0, 3);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(mesh_alone.centre[c], expected, 0.02 * expected) << c;
        EXPECT_NEAR(mesh_mis.centre[c], expected, 0.02 * expected) << c;
    }
    EXPECT_NE(mesh_alone.centre, mesh_mis.centre);
}

// An emissive sphere is no light of the light set (only meshes' triangles are): BSDF sampling
// alone finds it, so the floor's last vertex must keep its BSDF sample. A sphere of radiance L
// and radius r whose centre is D away, at θ from the floor's normal, sends E = π L (r/D)² cos θ;
// the floor returns E / π.
TEST(Lights, AnEmitterTheLightsCannotPickStillLightsTheLastVertex) {
    const double L = 3, r = 200;
    Material glow;
    glow.base_color_factor = Eigen::Vector4f(0, 0, 0, 1);
    glow.emission = Eigen::Vector3f::Constant(float(L));
    EmbreeDevice device;
    Mesh floor = test::square_mesh(4000);
    floor.materials[0].specular_weight = 0.0f;
    floor.materials[0].base_color_factor = Eigen::Vector4f(1, 1, 1, 1);
    ShapeBvh floor_shape(device, floor);
    ShapeBvh sphere(device, r, glow);
    // As shoot_floor's: the floor 1000 mm in front of the camera, facing it; the sphere 300 mm
    // above it and 300 mm to the side, off the centre pixels' line of sight.
    const RigidTransform cam_from_floor{axis_angle(Vec3::UnitX(), M_PI), Vec3(0, 0, 1000)};
    const RigidTransform cam_from_sphere{Mat3::Identity(), Vec3(300, 0, 700)};
    FrameScene scene(device,
                     {{&floor_shape, cam_from_floor, false}, {&sphere, cam_from_sphere, true}});
    const Environment dark;
    const LightSet lights(scene, {}, dark);
    ASSERT_FALSE(lights.samples_every_emitter());
    Camera cam = test::small_camera(33, 33);
    cam.K << 300, 0, 16.5, 0, 300, 16.5, 0, 0, 1;
    RenderSettings settings;
    settings.spp = 1024;
    settings.max_depth = 2;  // the floor's vertex is the last that gathers light
    const RgbImage img = render_rgb(scene, cam, lights, dark, Background{}, settings);
    double mean = 0;  // over the centre 5 × 5 pixels: 17 mm of floor, where E varies by < 1%
    for (int y = 14; y <= 18; ++y)
        for (int x = 14; x <= 18; ++x) mean += img.linear[size_t(y) * 33 + x].mean() / 25.0;
    const double D = std::sqrt(2.0) * 300, cos_theta = std::sqrt(0.5);
    const double expected = L * (r / D) * (r / D) * cos_theta;
    EXPECT_NEAR(mean, expected, 0.05 * expected);
}

TEST(Lights, EmissiveMeshIrradianceIsTheFormFactorToo) {
    const Mesh panel = side_panel(2.0f);  // the emitter above, as an emissive mesh instance
    FloorShot shot = shoot_floor({}, {}, 256, &panel, {Mat3::Identity(), Vec3(0, 0, 700)});
    const double E = side_light_irradiance();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(shot.centre[c], E / M_PI, 0.02 * E / M_PI) << c;
}

TEST(Lights, PointLightIsIntensityCosOverDistanceSquared) {
    const Vec3 pos(300, -200, 600);  // camera frame; the floor point is (0, 0, 1000)
    const Rgb intensity(4e5f, 2e5f, 1e5f);
    FloorShot shot = shoot_floor({}, {{pos, intensity}}, 4);
    const Vec3 d = pos - shot.p_cam;
    const double cos_theta = d.normalized().dot(Vec3(0, 0, -1));  // floor normal faces −z
    for (int c = 0; c < 3; ++c) {
        const double expected = intensity[c] * cos_theta / d.squaredNorm() / M_PI;
        // The pixel averages over its 3.3 mm footprint: 0.1% of spread.
        EXPECT_NEAR(shot.centre[c], expected, 2e-3 * expected) << c;
    }
}

TEST(Lights, LightsAtVeryDifferentDistancesAddUp) {
    // The choice weighs each light by what it sends to the shading point: a near rectangle, a
    // far one thirty times dimmer there, and a point light. Whatever it picks, the three
    // closed forms add up.
    const RectLight near_light = side_light();
    RectLight far_light = near_light;  // 3000 mm above the floor, beside the camera
    far_light.corner = Vec3(-1500, -300, -2000);
    far_light.radiance = Rgb(2, 2, 2);
    const Vec3 pos(-300, 200, 800);
    const Rgb intensity(3e4f, 3e4f, 3e4f);
    FloorShot shot = shoot_floor({near_light, far_light}, {{pos, intensity}}, 512);
    const double E_near = side_light_irradiance();
    // The far light: [−1500, −1100] × [−300, 300] at height 3000 from the point (0, 0).
    const double E_far =
        2 * corner_irradiance(2, 1500, 300, 3000) - 2 * corner_irradiance(2, 1100, 300, 3000);
    const Vec3 d = pos - shot.p_cam;
    const double E_point = intensity[0] * d.normalized().dot(Vec3(0, 0, -1)) / d.squaredNorm();
    ASSERT_LT(E_far, 0.05 * E_near);  // the case the choice must not starve
    const double expected = (E_near + E_far + E_point) / M_PI;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(shot.centre[c], expected, 0.02 * expected) << c;
}

TEST(Lights, TheChoiceFollowsWhatEachLightSendsToThePointAndStarvesNone) {
    EmbreeDevice device;
    ShapeBvh sphere(device, 10.0, Material{});
    RectLight near_light;  // 200 × 200 mm, 300 mm above the origin, facing it
    near_light.corner = Vec3(-100, -100, 300);
    near_light.edge_u = Vec3(0, 200, 0);
    near_light.edge_v = Vec3(200, 0, 0);
    near_light.radiance = Rgb(1, 1, 1);
    RectLight far_light = near_light;  // the same, 3000 mm away: a hundredth of the solid angle
    far_light.corner = Vec3(-100, -100, 3000);
    RectLight behind = near_light;  // faces away from the origin: sends it nothing
    behind.corner = Vec3(-100, -100, -300);
    FrameScene scene(device, {{&sphere, {Mat3::Identity(), Vec3(0, 5000, 0)}, false}},
                     {near_light, far_light, behind});
    const Environment black;
    const LightSet lights(scene, {}, black);
    int picks_near = 0, picks_far = 0, picks_behind = 0;
    const int n = 10000;
    for (int i = 0; i < n; ++i) {
        LightSample s;
        ASSERT_TRUE(
            lights.sample({Vec3::Zero(), Vec3::UnitZ()}, (i + 0.5) / n, Vec2(0.5, 0.5), &s));
        picks_near += s.distance < 1000 && s.wi.z() > 0;
        picks_far += s.distance > 1000;
        picks_behind += s.wi.z() < 0;
    }
    // 95% by the estimate (100 : 1), 5% shared evenly by the two that reach the point.
    EXPECT_NEAR(picks_near / double(n), 0.95 * 100 / 101 + 0.025, 0.002);
    EXPECT_NEAR(picks_far / double(n), 0.95 * 1 / 101 + 0.025, 0.002);
    EXPECT_EQ(picks_behind, 0);

    // Turned away from both (normal −z): neither can light a diffuse surface, the estimates are
    // 0 and the two that reach the point share evenly; the one behind still gets nothing.
    int turned_near = 0, turned_behind = 0;
    for (int i = 0; i < n; ++i) {
        LightSample s;
        ASSERT_TRUE(
            lights.sample({Vec3::Zero(), -Vec3::UnitZ()}, (i + 0.5) / n, Vec2(0.5, 0.5), &s));
        turned_near += s.distance < 1000 && s.wi.z() > 0;
        turned_behind += s.wi.z() < 0;
    }
    EXPECT_NEAR(turned_near / double(n), 0.5, 0.002);
    EXPECT_EQ(turned_behind, 0);
}

TEST(Lights, ARectangleLightHidesNothingBehindIt) {
    // A 2 × 2 m light between the camera and the floor, its emitting face towards the camera:
    // the camera sees that face (5) and, through it, the floor, which still sees the whole sky
    // (shadow rays pass lights, so every other ray must too): L_sky × albedo 1 = 0.5.
    RectLight light;
    light.corner = Vec3(-1000, -1000, 500);
    light.edge_u = Vec3(0, 2000, 0);
    light.edge_v = Vec3(2000, 0, 0);  // u × v = −z: towards the camera, away from the floor
    light.radiance = Rgb(5, 5, 5);
    const Environment sky(Rgb(0.5f, 0.5f, 0.5f));
    FloorShot shot = shoot_floor({light}, {}, 256, nullptr, {}, sky);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(shot.centre[c], 5.0 + 0.5, 0.01) << c;
}

TEST(Lights, ARectangleUnderASkyAddsItsFormFactorToTheSkys) {
    // The first test's light with a uniform sky: the choice now weighs three kinds of estimate
    // (a rectangle, a constant environment) and MIS must still add up.
    const Environment sky(Rgb(0.5f, 0.5f, 0.5f));
    FloorShot shot = shoot_floor({side_light()}, {}, 256, nullptr, {}, sky);
    const double E = side_light_irradiance();
    // The sky behind the light still reaches the floor: lights block nothing.
    const double expected = E / M_PI + 0.5;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(shot.centre[c], expected, 0.02 * expected) << c;
}

// The indirect clamp leaves direct light alone, whichever strategy finds it: light that the
// floor's BSDF sample hits is as direct as its light sample. Each source here is bright enough
// that every BSDF-found sample sums far above the limit of 10; clamping those (it did, taking
// the vertex the light was hit at for the bounce count) left the rectangle's floor 8% dark.
// max_depth 3, so that the floor's vertex, not the last one, samples its BSDF as well.
TEST(Lights, TheIndirectClampLeavesDirectLightAloneHoweverItIsFound) {
    const float clamp = 10.0f;
    RectLight bright = side_light();
    bright.radiance = Rgb(200, 200, 200);
    const double E = 100 * side_light_irradiance();
    FloorShot rect = shoot_floor({bright}, {}, 256, nullptr, {}, Environment(), clamp, 3);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rect.centre[c], E / M_PI, 0.02 * E / M_PI) << c;

    const Mesh panel = side_panel(200.0f);
    FloorShot mesh = shoot_floor({}, {}, 256, &panel, {Mat3::Identity(), Vec3(0, 0, 700)},
                                 Environment(), clamp, 3);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mesh.centre[c], E / M_PI, 0.02 * E / M_PI) << c;

    // A white floor under a uniform sky of radiance L returns L.
    const Environment sky(Rgb(50, 50, 50));
    FloorShot under_sky = shoot_floor({}, {}, 256, nullptr, {}, sky, clamp);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(under_sky.centre[c], 50.0, 0.02 * 50.0) << c;
}

TEST(Lights, ZeroPowerLightsGiveBlackNotNan) {
    RectLight dark;
    dark.corner = Vec3(100, -300, 700);
    dark.edge_u = Vec3(400, 0, 0);
    dark.edge_v = Vec3(0, 600, 0);
    dark.radiance = Rgb::Zero();
    FloorShot shot = shoot_floor({dark}, {{Vec3(0, 0, 500), Rgb::Zero()}}, 4);
    EXPECT_TRUE(shot.centre.allFinite());
    EXPECT_EQ(shot.centre, Rgb::Zero());
}

TEST(Lights, NegativeOrNonFiniteLightsAreErrors) {
    EmbreeDevice device;
    ShapeBvh sphere(device, 10.0, Material{});
    RectLight bad;
    bad.radiance = Rgb(-1, 0, 0);
    FrameScene scene(device, {{&sphere, {Mat3::Identity(), Vec3(0, 0, 100)}, false}}, {bad});
    const Environment black;
    EXPECT_THROW(LightSet(scene, {}, black), Error);
    FrameScene plain(device, {{&sphere, {Mat3::Identity(), Vec3(0, 0, 100)}, false}});
    EXPECT_THROW(LightSet(plain, {{Vec3(0, 0, std::nan("")), Rgb(1, 1, 1)}}, black), Error);
    RectLight flat;
    flat.edge_v = flat.edge_u;  // zero area
    EXPECT_THROW(
        FrameScene(device, {{&sphere, {Mat3::Identity(), Vec3(0, 0, 100)}, false}}, {flat}), Error);
}

// A 64 × 32 lat-long map: dim sky with one bright texel.
Environment spot_environment(const Mat3& env_from_cam) {
    std::vector<Rgb> texels(64 * 32, Rgb(0.1f, 0.1f, 0.1f));
    texels[10 * 64 + 40] = Rgb(500, 400, 300);
    return Environment(texels, 64, 32, Rgb(1, 1, 1), env_from_cam);
}

TEST(Environment, DensityIntegratesToOneAndMatchesSampledDirections) {
    const Environment env = spot_environment(axis_angle(Vec3(1, 1, 0), 0.7));
    // ∫ pdf dω over a fine grid in (θ, φ).
    double integral = 0;
    const int n_theta = 400, n_phi = 800;
    for (int i = 0; i < n_theta; ++i)
        for (int j = 0; j < n_phi; ++j) {
            const double theta = M_PI * (i + 0.5) / n_theta, phi = 2 * M_PI * (j + 0.5) / n_phi;
            const Vec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta));
            integral += env.pdf(d) * std::sin(theta) * (M_PI / n_theta) * (2 * M_PI / n_phi);
        }
    EXPECT_NEAR(integral, 1.0, 0.01);

    // Importance-sampled estimate of ∫ L dω against the texel sum, and pdf consistency.
    double estimate = 0, exact = 0;
    for (int y = 0; y < 32; ++y) {
        const double theta0 = M_PI * y / 32, theta1 = M_PI * (y + 1) / 32;
        const double solid_angle_per_texel = (std::cos(theta0) - std::cos(theta1)) * 2 * M_PI / 64;
        for (int x = 0; x < 64; ++x)
            exact += luminance(y == 10 && x == 40 ? Rgb(500, 400, 300) : Rgb(0.1f, 0.1f, 0.1f)) *
                     solid_angle_per_texel;
    }
    Rng rng(11);
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        Vec3 d;
        Rgb L;
        double pdf;
        const double u1 = rng.uniform(), u0 = rng.uniform();  // one draw a statement
        ASSERT_TRUE(env.sample(Vec2(u0, u1), &d, &L, &pdf));
        ASSERT_NEAR(d.norm(), 1.0, 1e-9);
        // pdf(d) finds θ again with acos, which near a pole (θ → 0) returns it only to ε / θ:
        // the two agree to ε / sin²θ relative, not better.
        const Vec3 d_env = axis_angle(Vec3(1, 1, 0), 0.7) * d;
        const double sin2 = d_env.x() * d_env.x() + d_env.z() * d_env.z();
        ASSERT_NEAR(pdf, env.pdf(d), pdf * (1e-6 + 1e-15 / sin2) + 1e-9);
        ASSERT_EQ(L, env.radiance(d));
        estimate += luminance(L) / pdf;
    }
    estimate /= n;
    EXPECT_NEAR(estimate, exact, 0.01 * exact);
}

TEST(Environment, LatLongConventionYUpRowZeroAtTheZenith) {
    std::vector<Rgb> texels(8 * 4, Rgb::Zero());
    texels[0 * 8 + 3] = Rgb(1, 0, 0);  // top row
    texels[3 * 8 + 5] = Rgb(0, 1, 0);  // bottom row
    const Environment env(texels, 8, 4, Rgb(1, 1, 1), Mat3::Identity());
    // Straight up (+y, near the zenith, at u ≈ 3.5/8 → φ = (u − 0.5)·2π) is the top row's red.
    const double phi_top = (3.5 / 8 - 0.5) * 2 * M_PI, theta_top = 0.5 / 4 * M_PI;
    EXPECT_EQ(env.radiance(Vec3(std::sin(theta_top) * std::sin(phi_top), std::cos(theta_top),
                                -std::sin(theta_top) * std::cos(phi_top))),
              Rgb(1, 0, 0));
    const double phi_bot = (5.5 / 8 - 0.5) * 2 * M_PI, theta_bot = 3.5 / 4 * M_PI;
    EXPECT_EQ(env.radiance(Vec3(std::sin(theta_bot) * std::sin(phi_bot), std::cos(theta_bot),
                                -std::sin(theta_bot) * std::cos(phi_bot))),
              Rgb(0, 1, 0));
}

}  // namespace
}  // namespace ov9d

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <filesystem>

namespace ov9d {
namespace {

TEST(Environment, LoadsAnExrLatLongMapThroughOpenImageIo) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("ov9d_env_" + std::to_string(::getpid()) + ".exr"))
                                 .string();
    // 8 × 4 map, texel (x, y) = (x, y, 1) / 8 in RGB; written with OpenImageIO as float EXR.
    std::vector<float> pixels(8 * 4 * 3);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            pixels[(y * 8 + x) * 3 + 0] = x / 8.0f;
            pixels[(y * 8 + x) * 3 + 1] = y / 8.0f;
            pixels[(y * 8 + x) * 3 + 2] = 1 / 8.0f;
        }
    {
        auto out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(path, OIIO::ImageSpec(8, 4, 3, OIIO::TypeDesc::FLOAT)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
        out->close();
    }
    const Environment env = load_environment(path, Rgb(2, 2, 2), Mat3::Identity());
    std::filesystem::remove(path);
    // The texel (5, 2): φ = (5.5/8 − 0.5)·2π, θ = 2.5/4·π; radiance = 2 × (5, 2, 1)/8.
    const double phi = (5.5 / 8 - 0.5) * 2 * M_PI, theta = 2.5 / 4 * M_PI;
    const Rgb L = env.radiance(
        Vec3(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)));
    EXPECT_TRUE(L.isApprox(Rgb(10 / 8.0f, 4 / 8.0f, 2 / 8.0f))) << L.transpose();
    EXPECT_FALSE(env.is_constant());
    EXPECT_THROW(load_environment("/nonexistent/sky.exr", Rgb(1, 1, 1), Mat3::Identity()), Error);
}

}  // namespace
}  // namespace ov9d
