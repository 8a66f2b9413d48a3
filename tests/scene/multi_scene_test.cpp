// Multi-object scenes as drawn from the recipe: every draw a pure function of its keys (the same
// bytes in any order of calls), every value inside its recipe range and filling it, objects
// repeated only when the set is too small (and then evenly), rotations uniform over SO(3) (χ²
// against the Haar measure's angle density, and a naive sampler fails the same test), and
// cameras that look at their point of interest from the requested distance and elevation.
#include "ov9d/scene/multi_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ov9d/core/error.h"
#include "ov9d/scene/sampling.h"
#include "render/chi2.h"

namespace ov9d {
namespace {

constexpr std::uint64_t kSeed = 11;
constexpr double kDeg = M_PI / 180.0;
constexpr int kDraws = 10000;

MultiRecipe recipe_from(const std::string& text = "{}") {
    return parse_multi_recipe(parse_json(text, "multi.json"), "multi.json");
}

// Bit-exact equality of what a draw produced.
bool same_bits(const Mat3& a, const Mat3& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * 9) == 0;
}
bool same_bits(const Vec3& a, const Vec3& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}
bool same_bits(const RigidTransform& a, const RigidTransform& b) {
    return same_bits(a.R, b.R) && same_bits(a.t, b.t);
}

bool same_scene(const MultiScene& a, const MultiScene& b) {
    if (a.objects != b.objects || a.distractors != b.distractors ||
        a.materials.size() != b.materials.size() || a.room_texture.image != b.room_texture.image)
        return false;
    for (size_t i = 0; i < a.materials.size(); ++i)
        if (a.materials[i].roughness != b.materials[i].roughness ||
            a.materials[i].specular != b.materials[i].specular)
            return false;
    const ProceduralTextureParams &p = a.room_texture.procedural, &q = b.room_texture.procedural;
    return p.kind == q.kind && p.period == q.period && p.noise_seed == q.noise_seed &&
           same_bits(p.color_a, q.color_a) && same_bits(p.color_b, q.color_b) &&
           p.grout_fraction == q.grout_fraction && p.turbulence == q.turbulence &&
           a.ceiling.strength == b.ceiling.strength &&
           same_bits(a.ceiling.color, b.ceiling.color) &&
           same_bits(a.point_light.position_world, b.point_light.position_world) &&
           same_bits(a.point_light.intensity, b.point_light.intensity);
}

double elevation_deg_of(const Vec3& offset) {
    return std::asin(std::clamp(offset.normalized().z(), -1.0, 1.0)) / kDeg;
}

TEST(MultiScene, SameKeysSameBytesInAnyOrder) {
    const MultiRecipe recipe = recipe_from(R"({"distractors": {"objects": "d", "count": [1, 4]}})");
    std::vector<MultiScene> forward, backward(20);
    for (int s = 0; s < 20; ++s) forward.push_back(sample_multi_scene(recipe, 40, 9, kSeed, s));
    for (int s = 19; s >= 0; --s) backward[size_t(s)] = sample_multi_scene(recipe, 40, 9, kSeed, s);
    for (int s = 0; s < 20; ++s) EXPECT_TRUE(same_scene(forward[size_t(s)], backward[size_t(s)]));
    EXPECT_FALSE(same_scene(forward[0], forward[1]));
    EXPECT_FALSE(same_scene(forward[0], sample_multi_scene(recipe, 40, 9, kSeed + 1, 0)));

    // Poses and cameras: interleaved calls give what calls in order give.
    const std::vector<Vec3> pois = {{0, 0, 50}, {100, -40, 30}, {-120, 80, 60}};
    const RigidTransform pose = sample_initial_pose(recipe, kSeed, 3, 2, 7);
    const CaptureDraw cam = sample_capture(recipe, kSeed, 3, 4, 1, pois);
    sample_initial_pose(recipe, kSeed, 3, 2, 6);
    sample_capture(recipe, kSeed, 3, 3, 1, pois);
    EXPECT_TRUE(same_bits(sample_initial_pose(recipe, kSeed, 3, 2, 7), pose));
    EXPECT_TRUE(
        same_bits(sample_capture(recipe, kSeed, 3, 4, 1, pois).cam_from_world, cam.cam_from_world));
    // Each key matters.
    EXPECT_FALSE(same_bits(sample_initial_pose(recipe, kSeed, 3, 2, 8), pose));
    EXPECT_FALSE(same_bits(sample_initial_pose(recipe, kSeed, 3, 1, 7), pose));
    EXPECT_FALSE(same_bits(sample_initial_pose(recipe, kSeed, 4, 2, 7), pose));
    EXPECT_FALSE(
        same_bits(sample_capture(recipe, kSeed, 3, 4, 2, pois).cam_from_world, cam.cam_from_world));
    EXPECT_FALSE(
        same_bits(sample_capture(recipe, kSeed, 3, 0, 1, pois).cam_from_world, cam.cam_from_world));
}

TEST(MultiScene, StreamsDoNotLeanOnEachOther) {
    // The object set's size changes which objects are drawn, and nothing else: slot materials,
    // the room and the lights have their own streams.
    const MultiRecipe recipe = recipe_from();
    for (int s = 0; s < 50; ++s) {
        const MultiScene a = sample_multi_scene(recipe, 30, 0, kSeed, s);
        const MultiScene b = sample_multi_scene(recipe, 7, 0, kSeed, s);
        ASSERT_EQ(a.objects.size(), b.objects.size());  // the count comes first
        for (size_t i = 0; i < a.materials.size(); ++i) {
            EXPECT_EQ(a.materials[i].roughness, b.materials[i].roughness);
            EXPECT_EQ(a.materials[i].specular, b.materials[i].specular);
        }
        EXPECT_EQ(a.room_texture.procedural.noise_seed, b.room_texture.procedural.noise_seed);
        EXPECT_TRUE(same_bits(a.point_light.position_world, b.point_light.position_world));
        EXPECT_EQ(a.ceiling.strength, b.ceiling.strength);
    }
    // A slot's material does not depend on how many slots the scene has.
    const MultiRecipe more = recipe_from(R"({"objects": {"count": [20, 20]}})");
    const MultiRecipe fewer = recipe_from(R"({"objects": {"count": [5, 5]}})");
    const MultiScene m = sample_multi_scene(more, 40, 0, kSeed, 2);
    const MultiScene f = sample_multi_scene(fewer, 40, 0, kSeed, 2);
    for (size_t i = 0; i < 5; ++i) EXPECT_EQ(m.materials[i].roughness, f.materials[i].roughness);
}

TEST(MultiScene, SceneDrawsStayInsideAndFillTheirRanges) {
    const MultiRecipe recipe = recipe_from();
    std::map<int, int> counts;
    std::map<ProceduralKind, int> kinds;
    std::set<int> periods[4];
    double r_lo = 1, r_hi = 0, s_lo = 1, s_hi = 0, st_lo = 10, st_hi = 0, c_lo = 1, c_hi = 0;
    double radius_lo = 1e9, radius_hi = 0, el_lo = 90, el_hi = 0;
    for (int s = 0; s < kDraws; ++s) {
        const MultiScene scene = sample_multi_scene(recipe, 100, 0, kSeed, s);
        ASSERT_EQ(scene.scene_index, s);
        const int n = int(scene.objects.size());
        ASSERT_GE(n, 5);
        ASSERT_LE(n, 20);
        ++counts[n];
        ASSERT_EQ(scene.slot_count(), n);
        ASSERT_EQ(int(scene.materials.size()), n);
        for (const SlotMaterial& m : scene.materials) {
            ASSERT_GE(m.roughness, 0);
            ASSERT_LE(m.roughness, 1);
            ASSERT_GE(m.specular, 0);
            ASSERT_LE(m.specular, 1);
            r_lo = std::min(r_lo, m.roughness), r_hi = std::max(r_hi, m.roughness);
            s_lo = std::min(s_lo, m.specular), s_hi = std::max(s_hi, m.specular);
        }
        ASSERT_GE(scene.ceiling.strength, 3);
        ASSERT_LE(scene.ceiling.strength, 6);
        st_lo = std::min(st_lo, scene.ceiling.strength);
        st_hi = std::max(st_hi, scene.ceiling.strength);
        for (const Vec3& color : {scene.ceiling.color, scene.point_light.color}) {
            ASSERT_GE(color.minCoeff(), 0.5);
            ASSERT_LE(color.maxCoeff(), 1.0);
            c_lo = std::min(c_lo, color.minCoeff()), c_hi = std::max(c_hi, color.maxCoeff());
        }
        const Vec3 p = scene.point_light.position_world;
        const double el = elevation_deg_of(p);
        ASSERT_GE(p.norm(), 1000 - 1e-9);
        ASSERT_LE(p.norm(), 1500 + 1e-9);
        ASSERT_GE(el, 5 - 1e-9);
        ASSERT_LE(el, 89 + 1e-9);
        radius_lo = std::min(radius_lo, p.norm()), radius_hi = std::max(radius_hi, p.norm());
        el_lo = std::min(el_lo, el), el_hi = std::max(el_hi, el);
        // Blender's power / 4π per steradian, per mm².
        const Vec3 expected = 200 / (4 * M_PI) * 1e6 * scene.point_light.color;
        ASSERT_NEAR((scene.point_light.intensity - expected).norm(), 0, 1e-6);

        const ProceduralTextureParams& t = scene.room_texture.procedural;
        ASSERT_FALSE(scene.room_texture.from_folder());
        ++kinds[t.kind];
        periods[int(t.kind)].insert(t.period);
        ASSERT_EQ(t.size_px, 512);
        ASSERT_GE(t.color_a.minCoeff(), 0.05);
        ASSERT_LE(t.color_b.maxCoeff(), 0.8);
        ASSERT_GE(t.grout_fraction, 0.02);
        ASSERT_LE(t.grout_fraction, 0.08);
        ASSERT_GE(t.turbulence, 0.5);
        ASSERT_LE(t.turbulence, 3);
    }
    // Every count of [5, 20] about equally often (1/16 each).
    ASSERT_EQ(counts.size(), 16u);
    for (const auto& [n, c] : counts) EXPECT_NEAR(double(c) / kDraws, 1.0 / 16, 0.01) << n;
    EXPECT_LT(r_lo, 0.01);
    EXPECT_GT(r_hi, 0.99);
    EXPECT_LT(s_lo, 0.01);
    EXPECT_GT(s_hi, 0.99);
    EXPECT_LT(st_lo, 3.01);
    EXPECT_GT(st_hi, 5.99);
    EXPECT_LT(c_lo, 0.501);
    EXPECT_GT(c_hi, 0.999);
    EXPECT_LT(radius_lo, 1001);
    EXPECT_GT(radius_hi, 1499);
    // BlenderProc's shell: cot²(elevation) uniform, so the lowest elevations are the likeliest
    // and 89° is reached only 1 time in 2 · 10⁵ — but 45° is passed.
    EXPECT_LT(el_lo, 5.01);
    EXPECT_GT(el_hi, 45);
    for (const auto& [kind, c] : kinds) EXPECT_NEAR(double(c) / kDraws, 0.25, 0.02);
    EXPECT_EQ(periods[int(ProceduralKind::Checker)], (std::set<int>{2, 4, 6, 8}));
    EXPECT_EQ(periods[int(ProceduralKind::Noise)], (std::set<int>{2, 3, 4, 5, 6, 7, 8}));
    EXPECT_EQ(periods[int(ProceduralKind::Tiles)], (std::set<int>{2, 3, 4, 5, 6}));
    EXPECT_EQ(*periods[int(ProceduralKind::Wood)].begin(), 8);
    EXPECT_EQ(*periods[int(ProceduralKind::Wood)].rbegin(), 32);
}

TEST(MultiScene, ObjectsRepeatOnlyWhenTheSetIsTooSmall) {
    const MultiRecipe recipe = recipe_from(R"({"objects": {"count": [5, 20]}})");
    std::vector<int> picked(50, 0);
    for (int s = 0; s < 2000; ++s) {
        const MultiScene scene = sample_multi_scene(recipe, 50, 0, kSeed, s);
        EXPECT_FALSE(scene.objects_with_replacement);
        const std::set<int> distinct(scene.objects.begin(), scene.objects.end());
        ASSERT_EQ(distinct.size(), scene.objects.size());
        for (int i : scene.objects) {
            ASSERT_GE(i, 0);
            ASSERT_LT(i, 50);
            ++picked[size_t(i)];
        }
    }
    // Each object of the set as likely as any other: 12.5 per scene of 50, 2000 scenes.
    const double mean = 2000 * 12.5 / 50;
    for (int i = 0; i < 50; ++i) EXPECT_NEAR(picked[size_t(i)], mean, 5 * std::sqrt(mean)) << i;

    // A set as large as the count: a permutation of it.
    const MultiRecipe twenty = recipe_from(R"({"objects": {"count": 20}})");
    const MultiScene exact = sample_multi_scene(twenty, 20, 0, kSeed, 0);
    EXPECT_FALSE(exact.objects_with_replacement);
    EXPECT_EQ(std::set<int>(exact.objects.begin(), exact.objects.end()).size(), 20u);

    // Smaller: every object ⌊20/3⌋ or ⌈20/3⌉ times, flagged.
    for (int s = 0; s < 100; ++s) {
        const MultiScene small = sample_multi_scene(twenty, 3, 0, kSeed, s);
        EXPECT_TRUE(small.objects_with_replacement);
        ASSERT_EQ(small.objects.size(), 20u);
        for (int i = 0; i < 3; ++i) {
            const auto n = std::count(small.objects.begin(), small.objects.end(), i);
            EXPECT_TRUE(n == 6 || n == 7) << i << ": " << n;
        }
    }
    // A one-object set fills every slot with it.
    const MultiScene one = sample_multi_scene(twenty, 1, 0, kSeed, 0);
    EXPECT_EQ(one.objects, std::vector<int>(20, 0));
}

TEST(MultiScene, DistractorsComeFromTheirOwnSetAfterTheObjects) {
    const MultiRecipe recipe = recipe_from(R"({"distractors": {"objects": "d", "count": [4, 6]}})");
    for (int s = 0; s < 200; ++s) {
        const MultiScene scene = sample_multi_scene(recipe, 30, 5, kSeed, s);
        const int m = int(scene.distractors.size());
        ASSERT_GE(m, 4);
        ASSERT_LE(m, 6);
        EXPECT_EQ(scene.distractors_with_replacement, m > 5);
        EXPECT_EQ(scene.slot_count(), int(scene.objects.size()) + m);
        EXPECT_EQ(int(scene.materials.size()), scene.slot_count());
        for (int i : scene.distractors) ASSERT_TRUE(i >= 0 && i < 5);
    }
    EXPECT_THROW(sample_multi_scene(recipe, 30, 0, kSeed, 0), Error);
    EXPECT_THROW(sample_multi_scene(recipe_from(), 0, 0, kSeed, 0), Error);
    // No distractors asked for: an empty distractor set is fine.
    EXPECT_TRUE(sample_multi_scene(recipe_from(), 30, 0, kSeed, 0).distractors.empty());
}

TEST(MultiScene, RoomTextureFromAFolderIsAnIndexIntoIt) {
    const MultiRecipe recipe = recipe_from(R"({"room": {"textures": "/textures"}})");
    std::vector<int> seen(7, 0);
    for (int s = 0; s < 700; ++s) {
        const MultiScene scene = sample_multi_scene(recipe, 10, 0, kSeed, s, 7);
        ASSERT_TRUE(scene.room_texture.from_folder());
        ASSERT_LT(scene.room_texture.image, 7);
        ++seen[size_t(scene.room_texture.image)];
    }
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(seen[size_t(i)], 100, 40) << i;
    try {
        sample_multi_scene(recipe, 10, 0, kSeed, 0, 0);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "multi.json");
        EXPECT_NE(e.reason().find("room.textures: no images"), std::string::npos) << e.reason();
    }
}

TEST(MultiScene, InitialPosesFillThePlacementBox) {
    const MultiRecipe recipe = recipe_from();
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9), sum = Vec3::Zero();
    for (int a = 0; a < kDraws; ++a) {
        const RigidTransform pose = sample_initial_pose(recipe, kSeed, 0, a % 20, a / 20);
        ASSERT_TRUE(is_rotation(pose.R, 1e-12));
        const Vec3& p = pose.t;
        ASSERT_TRUE(p.x() >= -300 && p.x() <= 300 && p.y() >= -300 && p.y() <= 300) << p;
        ASSERT_TRUE(p.z() >= 0 && p.z() <= 600) << p;
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p), sum += p;
    }
    EXPECT_LT(lo.x(), -280);
    EXPECT_LT(lo.y(), -280);
    EXPECT_LT(lo.z(), 2);
    EXPECT_GT(hi.x(), 280);
    EXPECT_GT(hi.y(), 280);
    EXPECT_GT(hi.z(), 580);
    // z is uniform in [0, max] with max uniform in [400, 600]: E[z] = 250 (σ of the mean ≈ 1.4);
    // x between symmetric corners: E[x] = 0.
    const Vec3 mean = sum / kDraws;
    EXPECT_NEAR(mean.z(), 250, 6);
    EXPECT_NEAR(mean.x(), 0, 6);
    EXPECT_NEAR(mean.y(), 0, 6);
    // A fixed box is exact.
    const MultiRecipe fixed =
        recipe_from(R"({"placement": {"min_mm": [10, 20, 30], "max_mm": [10, 20, 30]}})");
    EXPECT_EQ(sample_initial_pose(fixed, kSeed, 1, 2, 3).t, Vec3(10, 20, 30));
}

// The rotation angle θ of a Haar-uniform rotation has density (1 − cos θ) / π on [0, π].
std::vector<double> angle_histogram(const std::vector<Mat3>& rotations, int bins) {
    std::vector<double> h(size_t(bins), 0);
    for (const Mat3& R : rotations)
        ++h[size_t(std::min(bins - 1, int(rotation_angle(R) / M_PI * bins)))];
    return h;
}

std::vector<double> expected_angle_counts(int n, int bins) {
    const auto cdf = [](double t) { return (t - std::sin(t)) / M_PI; };
    std::vector<double> e;
    for (int b = 0; b < bins; ++b)
        e.push_back(n * (cdf(M_PI * (b + 1) / bins) - cdf(M_PI * b / bins)));
    return e;
}

TEST(MultiScene, RotationsAreUniformOverSO3) {
    const MultiRecipe recipe = recipe_from();
    constexpr int n = 100000, bins = 30;
    std::vector<Mat3> drawn;
    Mat3 mean = Mat3::Zero(), mean_sq = Mat3::Zero();
    std::vector<double> polar(bins, 0), azimuth(bins, 0);
    for (int i = 0; i < n; ++i) {
        const Mat3 R = sample_initial_pose(recipe, kSeed, i / 100, i % 100, 0).R;
        drawn.push_back(R);
        mean += R;
        mean_sq += R.cwiseProduct(R);
        // Where the model's z axis goes: uniform on the sphere (z uniform in [−1, 1]).
        const Vec3 z = R.col(2);
        ++polar[size_t(std::min(bins - 1, int((z.z() + 1) / 2 * bins)))];
        ++azimuth[size_t(
            std::min(bins - 1, int((std::atan2(z.y(), z.x()) + M_PI) / (2 * M_PI) * bins)))];
    }
    mean /= n;
    mean_sq /= n;
    // Haar moments: E[R_ij] = 0, E[R_ij²] = 1/3 (σ of the means ≈ 0.0018 and 0.0009).
    EXPECT_LT(mean.cwiseAbs().maxCoeff(), 0.01) << mean;
    EXPECT_LT((mean_sq - Mat3::Constant(1.0 / 3)).cwiseAbs().maxCoeff(), 0.005) << mean_sq;

    const std::vector<double> flat(bins, double(n) / bins);
    const auto angle =
        test::chi2_test(angle_histogram(drawn, bins), expected_angle_counts(n, bins), 0.01, 3);
    EXPECT_TRUE(angle.pass) << angle.message;
    const auto z_polar = test::chi2_test(polar, flat, 0.01, 3);
    EXPECT_TRUE(z_polar.pass) << z_polar.message;
    const auto z_azimuth = test::chi2_test(azimuth, flat, 0.01, 3);
    EXPECT_TRUE(z_azimuth.pass) << z_azimuth.message;

    // The test has the power to tell: Euler angles drawn uniformly fail it.
    Rng rng(5);
    std::vector<Mat3> euler;
    for (int i = 0; i < n; ++i) {
        const double a = rng.uniform(-M_PI, M_PI), b = rng.uniform(-M_PI, M_PI),
                     c = rng.uniform(-M_PI, M_PI);
        euler.push_back(axis_angle(Vec3::UnitZ(), c) * axis_angle(Vec3::UnitY(), b) *
                        axis_angle(Vec3::UnitX(), a));
    }
    EXPECT_FALSE(
        test::chi2_test(angle_histogram(euler, bins), expected_angle_counts(n, bins), 0.01, 3)
            .pass);
}

TEST(MultiScene, ShoemakesQuaternionCoversTheUnitCubeCorners) {
    // Corners of the cube land on the quaternion's axes: the identity, and half turns about x,
    // y and z.
    EXPECT_TRUE(rotation_from_unit_cube(1, 0.3, 0).isApprox(Mat3::Identity(), 1e-12));
    EXPECT_TRUE(rotation_from_unit_cube(1, 0.3, 0.25)
                    .isApprox(Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix(), 1e-12));
    EXPECT_TRUE(rotation_from_unit_cube(0, 0.25, 0)
                    .isApprox(Eigen::AngleAxisd(M_PI, Vec3::UnitX()).toRotationMatrix(), 1e-12));
    EXPECT_TRUE(rotation_from_unit_cube(0, 0, 0).isApprox(
        Eigen::AngleAxisd(M_PI, Vec3::UnitY()).toRotationMatrix(), 1e-12));
    for (double u : {0.0, 0.3, 0.999})
        EXPECT_TRUE(is_rotation(rotation_from_unit_cube(u, 1 - u, u * u), 1e-12));
}

TEST(MultiScene, ElevationSamplersFollowTheirDistributions) {
    // BlenderProc's shell sampler restated as it is written: a point uniform in the disk of
    // radius cot(lo) on the plane z = 1, rejected inside cot(hi).
    Rng reference(3);
    const double cot_lo = 1 / std::tan(5 * kDeg), cot_hi = 1 / std::tan(89 * kDeg);
    std::vector<double> blenderproc;
    while (blenderproc.size() < size_t(kDraws)) {
        const double r = cot_lo * std::sqrt(reference.uniform());
        if (r <= cot_hi) continue;
        blenderproc.push_back(std::atan2(1.0, r) / kDeg);
    }
    for (const char* mode : {"blenderproc", "area", "uniform"}) {
        SCOPED_TRACE(mode);
        const MultiRecipe recipe = recipe_from(std::string(R"({"captures": {"center": "poi",
            "elevation_sampling": ")") + mode + R"("}})");
        const ElevationSampling sampling = recipe.captures.shell.sampling;
        std::vector<double> drawn;
        for (int i = 0; i < kDraws; ++i)
            drawn.push_back(sample_capture(recipe, kSeed, 0, 0, i, {Vec3(0, 0, 40)}).elevation_deg);
        for (double e : {5.5, 7.054, 10.0, 20.0, 45.0, 70.0, 88.0}) {
            const double p = elevation_survival(sampling, 5, 89, e);
            const double seen =
                double(std::count_if(drawn.begin(), drawn.end(), [&](double d) { return d >= e; }));
            const double sigma = std::sqrt(p * (1 - p) / kDraws);
            EXPECT_NEAR(seen / kDraws, p, 5 * sigma + 1e-4) << e;
            if (sampling == ElevationSampling::BlenderProc) {
                const double ref = double(std::count_if(blenderproc.begin(), blenderproc.end(),
                                                        [&](double d) { return d >= e; }));
                EXPECT_NEAR(ref / kDraws, p, 5 * sigma + 1e-4) << e;
            }
        }
    }
    // The closed forms at a few points: half of BlenderProc's mass lies below 7.054°.
    EXPECT_NEAR(elevation_survival(ElevationSampling::BlenderProc, 5, 89, 7.054), 0.5, 1e-3);
    EXPECT_NEAR(elevation_survival(ElevationSampling::Area, 0, 90, 30), 0.5, 1e-12);
    EXPECT_NEAR(elevation_survival(ElevationSampling::Uniform, 5, 89, 47), 0.5, 1e-12);
}

TEST(MultiScene, CamerasLookAtTheirPoiFromTheShell) {
    const std::vector<Vec3> pois = {{0, 0, 40}, {150, -60, 25}, {-200, 120, 70}, {30, 250, 10}};
    for (const char* center : {"poi", "origin"}) {
        SCOPED_TRACE(center);
        const MultiRecipe recipe = recipe_from(std::string(R"({"captures": {"center": ")") +
                                               center + R"(", "poi": "random"}})");
        std::vector<int> looked(pois.size(), 0);
        double r_lo = 1e9, r_hi = 0, roll_lo = 180, roll_hi = -180;
        for (int i = 0; i < kDraws; ++i) {
            const CaptureDraw c = sample_capture(recipe, kSeed, i % 7, i % 5, i, pois);
            ASSERT_TRUE(is_rotation(c.cam_from_world.R, 1e-12));
            ASSERT_TRUE(c.poi_index >= 0 && c.poi_index < int(pois.size()));
            ++looked[size_t(c.poi_index)];
            EXPECT_TRUE(same_bits(c.poi_world, pois[size_t(c.poi_index)]));
            // The shell's centre, and the eye on it at the drawn radius and elevation.
            const Vec3 centre = std::string(center) == "poi" ? c.poi_world : Vec3::Zero();
            ASSERT_TRUE(same_bits(c.shell_center_world, centre));
            const Vec3 offset = c.eye_world - centre;
            ASSERT_NEAR(offset.norm(), c.radius_mm, 1e-9);
            ASSERT_NEAR(elevation_deg_of(offset), c.elevation_deg, 1e-9);
            ASSERT_NEAR(std::atan2(offset.y(), offset.x()) / kDeg,
                        c.azimuth_deg > 180 ? c.azimuth_deg - 360 : c.azimuth_deg, 1e-9);
            ASSERT_GE(c.radius_mm, 440);
            ASSERT_LE(c.radius_mm, 1420);
            ASSERT_GE(c.elevation_deg, 5);
            ASSERT_LE(c.elevation_deg, 89);
            // The camera stands at the eye, and the POI is on its optical axis, in front.
            ASSERT_NEAR((c.cam_from_world * c.eye_world).norm(), 0, 1e-9);
            const Vec3 poi_cam = c.cam_from_world * c.poi_world;
            const double d = (c.eye_world - c.poi_world).norm();
            ASSERT_NEAR(poi_cam.x(), 0, 1e-9 * d);
            ASSERT_NEAR(poi_cam.y(), 0, 1e-9 * d);
            ASSERT_NEAR(poi_cam.z(), d, 1e-9 * d);
            r_lo = std::min(r_lo, c.radius_mm), r_hi = std::max(r_hi, c.radius_mm);
            roll_lo = std::min(roll_lo, c.roll_deg), roll_hi = std::max(roll_hi, c.roll_deg);
        }
        for (int n : looked) EXPECT_NEAR(double(n) / kDraws, 0.25, 0.02);
        EXPECT_LT(r_lo, 445);
        EXPECT_GT(r_hi, 1415);
        EXPECT_LT(roll_lo, -179);
        EXPECT_GT(roll_hi, 179);
    }
}

TEST(MultiScene, RollTurnsTheImageAboutTheOpticalAxis) {
    const std::vector<Vec3> pois = {{20, -10, 40}};
    const MultiRecipe level = recipe_from(R"({"captures": {"roll_deg": 0}})");
    const MultiRecipe rolled = recipe_from(R"({"captures": {"roll_deg": 30}})");
    for (int i = 0; i < 100; ++i) {
        const CaptureDraw a = sample_capture(level, kSeed, 0, 0, i, pois);
        const CaptureDraw b = sample_capture(rolled, kSeed, 0, 0, i, pois);
        // Without roll the world's up points up in the image (camera y is down).
        EXPECT_LT(a.cam_from_world.R.row(1).z(), 0);
        EXPECT_NEAR(a.cam_from_world.R.row(0).z(), 0, 1e-12);  // the horizon is level
        // Same eye; the rotation between the two is 30° about the optical axis.
        EXPECT_TRUE(same_bits(a.eye_world, b.eye_world));
        const Mat3 delta = b.cam_from_world.R * a.cam_from_world.R.transpose();
        EXPECT_TRUE(delta.isApprox(axis_angle(Vec3::UnitZ(), 30 * kDeg), 1e-12));
    }
}

TEST(MultiScene, CentralPoiIsTheOneNearestTheMean) {
    // Four points around a fifth: whatever subset holds the fifth, it is the nearest to the
    // mean; with a subset as large as the set it is always chosen.
    const std::vector<Vec3> pois = {
        {500, 500, 0}, {-500, 500, 0}, {500, -500, 0}, {-500, -500, 0}, {10, 0, 0}};
    const MultiRecipe all = recipe_from(R"({"captures": {"poi_subset": 15}})");
    for (int i = 0; i < 200; ++i) EXPECT_EQ(sample_capture(all, kSeed, 0, 0, i, pois).poi_index, 4);
    // A subset of one: each point as often as another.
    const MultiRecipe one = recipe_from(R"({"captures": {"poi_subset": 1}})");
    std::vector<int> seen(5, 0);
    for (int i = 0; i < 5000; ++i)
        ++seen[size_t(sample_capture(one, kSeed, 1, 2, i, pois).poi_index)];
    for (int n : seen) EXPECT_NEAR(n, 1000, 150);
    // A subset of two: both are equally near their mean, and the tie goes to the one drawn
    // first (as numpy's argmin over BlenderProc's subset), so the fifth point 1 time in 5.
    const MultiRecipe two = recipe_from(R"({"captures": {"poi_subset": 2}})");
    int fifth = 0;
    for (int i = 0; i < 5000; ++i)
        fifth += sample_capture(two, kSeed, 1, 2, i, pois).poi_index == 4;
    EXPECT_NEAR(fifth / 5000.0, 0.2, 0.03);
    EXPECT_THROW(sample_capture(all, kSeed, 0, 0, 0, {}), Error);
}

TEST(MultiScene, CaptureRulesAsTheRecipeSays) {
    const CapturesRecipe c = recipe_from().captures;  // 300 mm, 1 target at ≥ 0.1
    EXPECT_TRUE(capture_accepted(c, 300, {0.1}));
    EXPECT_FALSE(capture_accepted(c, 299.9, {1.0, 1.0}));
    EXPECT_FALSE(capture_accepted(c, 1000, {0.05, 0.0999}));
    EXPECT_FALSE(capture_accepted(c, 1000, {}));
    EXPECT_TRUE(capture_accepted(c, std::numeric_limits<double>::infinity(), {0, 0.5}));
    const CapturesRecipe three =
        recipe_from(R"({"captures": {"min_visible_objects": 3, "min_visible_fraction": 0.5}})")
            .captures;
    EXPECT_FALSE(capture_accepted(three, 1000, {0.9, 0.9, 0.49, 1.0 / 3}));
    EXPECT_TRUE(capture_accepted(three, 1000, {0.9, 0.5, 0.49, 0.6}));
    const CapturesRecipe none = recipe_from(R"({"captures": {"min_visible_objects": 0}})").captures;
    EXPECT_TRUE(capture_accepted(none, 300, {}));
}

}  // namespace
}  // namespace ov9d
