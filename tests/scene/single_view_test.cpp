// Single-object views, checked by their statistics over a few thousand draws: camera distance
// uniform in its range, directions area-uniform on the sphere, the optical axis through the
// object's centre, no roll unless asked for, lights where the recipe puts them and as bright
// as it says; and every view a pure function of (seed, object name, view).
#include "ov9d/scene/single_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "ov9d/io/bop_json.h"

namespace ov9d {
namespace {

constexpr int kViews = 4000;
constexpr double kDiagonal = 250.0;  // mm
constexpr std::uint64_t kSeed = 7;
constexpr double kDeg = M_PI / 180.0;

SingleRecipe recipe_from(const std::string& text = "{}") {
    return parse_single_recipe(parse_json(text, "recipe"), "recipe");
}

Vec3 camera_centre(const RigidTransform& cam_from_world) {
    return cam_from_world.inverse().t;
}

double elevation_deg(const Vec3& p, const Vec3& up) {
    return std::asin(std::clamp(p.normalized().dot(up.normalized()), -1.0, 1.0)) / kDeg;
}

Vec3 rect_centre(const ViewLight& l) {
    return l.position_world + 0.5 * (l.edge_u_world + l.edge_v_world);
}

TEST(SingleView, DistanceIsUniformInItsRange) {
    const SingleRecipe recipe = recipe_from();
    const std::uint64_t key = object_key("bottle_001");
    double sum = 0, lo = 1e9, hi = 0;
    int below_4 = 0;
    for (int v = 0; v < kViews; ++v) {
        const SingleView view = sample_single_view(recipe, kDiagonal, kSeed, key, v);
        EXPECT_EQ(view.view, v);
        const double d = camera_centre(view.cam_from_world).norm() / kDiagonal;
        ASSERT_GE(d, 3.0 - 1e-12);
        ASSERT_LE(d, 5.0 + 1e-12);
        sum += d;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
        below_4 += d < 4.0;
    }
    EXPECT_NEAR(sum / kViews, 4.0, 0.05);
    EXPECT_NEAR(double(below_4) / kViews, 0.5, 0.03);
    // It fills the range.
    EXPECT_LT(lo, 3.01);
    EXPECT_GT(hi, 4.99);
}

TEST(SingleView, OpticalAxisPassesThroughTheObjectCentre) {
    const SingleRecipe recipe = recipe_from();
    const std::uint64_t key = object_key("can_001");
    for (int v = 0; v < kViews; ++v) {
        const SingleView view = sample_single_view(recipe, kDiagonal, kSeed, key, v);
        ASSERT_TRUE(is_rotation(view.cam_from_world.R, 1e-12));
        const Vec3 origin_cam = view.cam_from_world * Vec3::Zero();
        const double distance = camera_centre(view.cam_from_world).norm();
        ASSERT_NEAR(origin_cam.x(), 0, 1e-9 * distance);
        ASSERT_NEAR(origin_cam.y(), 0, 1e-9 * distance);
        ASSERT_NEAR(origin_cam.z(), distance, 1e-9 * distance);
    }
}

TEST(SingleView, DirectionsAreAreaUniformOverTheSphere) {
    const SingleRecipe recipe = recipe_from();
    const std::uint64_t key = object_key("duck_001");
    Vec3 mean = Vec3::Zero();
    int slice = 0, above = 0;
    for (int v = 0; v < kViews; ++v) {
        const SingleView view = sample_single_view(recipe, kDiagonal, kSeed, key, v);
        const Vec3 dir = camera_centre(view.cam_from_world).normalized();
        mean += dir;
        const double h = dir.dot(recipe.up);
        slice += h >= 0 && h <= 0.5;
        above += h > 0;
    }
    mean /= kViews;
    EXPECT_LT(mean.norm(), 0.05) << mean.transpose();
    // Archimedes: the height of an area-uniform point on the sphere is uniform in [-1, 1].
    EXPECT_NEAR(double(slice) / kViews, 0.25, 0.03);
    EXPECT_NEAR(double(above) / kViews, 0.5, 0.03);
}

TEST(SingleView, ElevationLimitsAreRespected) {
    // Another up axis, and a band above the horizon: sin(elevation) uniform in the band.
    const SingleRecipe recipe = recipe_from(R"({"elevation_deg": [10, 60], "up": [0, 0, 1]})");
    const std::uint64_t key = object_key("teapot_001");
    const double s_lo = std::sin(10 * kDeg), s_hi = std::sin(60 * kDeg);
    double sum_s = 0, lo = 90, hi = -90;
    for (int v = 0; v < kViews; ++v) {
        const SingleView view = sample_single_view(recipe, kDiagonal, kSeed, key, v);
        const double el = elevation_deg(camera_centre(view.cam_from_world), Vec3::UnitZ());
        ASSERT_GE(el, 10 - 1e-9);
        ASSERT_LE(el, 60 + 1e-9);
        sum_s += std::sin(el * kDeg);
        lo = std::min(lo, el);
        hi = std::max(hi, el);
    }
    EXPECT_NEAR(sum_s / kViews, 0.5 * (s_lo + s_hi), 0.015);
    EXPECT_LT(lo, 11);
    EXPECT_GT(hi, 59);

    // A constant elevation is exact.
    const SingleRecipe flat = recipe_from(R"({"elevation_deg": 0})");
    for (int v = 0; v < 100; ++v) {
        const SingleView view = sample_single_view(flat, kDiagonal, kSeed, key, v);
        EXPECT_NEAR(camera_centre(view.cam_from_world).normalized().dot(flat.up), 0, 1e-12);
    }
}

// The roll of a view: the angle (degrees) by which the world's up, seen in the image, is turned
// away from the image's up (−v); 0 when the image's up is the world up projected.
double roll_deg(const RigidTransform& cam_from_world, const Vec3& up, bool* defined) {
    const Vec3 up_cam = cam_from_world.R * up;
    *defined = std::hypot(up_cam.x(), up_cam.y()) > 1e-6;
    return std::atan2(up_cam.x(), -up_cam.y()) / kDeg;
}

TEST(SingleView, NoRollByDefaultUpPointsUpInTheImage) {
    const SingleRecipe recipe = recipe_from();
    const std::uint64_t key = object_key("bottle_001");
    for (int v = 0; v < kViews; ++v) {
        const SingleView view = sample_single_view(recipe, kDiagonal, kSeed, key, v);
        // The camera's y axis (down in the image) points against up.
        ASSERT_LE(view.cam_from_world.R.row(1).dot(recipe.up), 1e-12);
        // And x is level: the image's up is the world's up projected.
        ASSERT_NEAR(view.cam_from_world.R.row(0).dot(recipe.up), 0, 1e-12);
        bool defined;
        const double roll = roll_deg(view.cam_from_world, recipe.up, &defined);
        if (defined) {
            ASSERT_NEAR(roll, 0, 1e-6);
        }
    }
}

TEST(SingleView, RollStaysInItsRangeAndKeepsTheAxis) {
    const SingleRecipe recipe = recipe_from(R"({"roll_deg": [-30, 20]})");
    const SingleRecipe level = recipe_from();
    const std::uint64_t key = object_key("bottle_001");
    double lo = 180, hi = -180, sum = 0;
    int n = 0;
    for (int v = 0; v < kViews; ++v) {
        const SingleView view = sample_single_view(recipe, kDiagonal, kSeed, key, v);
        ASSERT_TRUE(is_rotation(view.cam_from_world.R, 1e-12));
        const Vec3 origin_cam = view.cam_from_world * Vec3::Zero();
        ASSERT_NEAR(origin_cam.x(), 0, 1e-9 * origin_cam.z());
        ASSERT_NEAR(origin_cam.y(), 0, 1e-9 * origin_cam.z());
        // Roll only turns about the optical axis: the camera stands where it would unrolled.
        const SingleView unrolled = sample_single_view(level, kDiagonal, kSeed, key, v);
        ASSERT_NEAR(
            (camera_centre(view.cam_from_world) - camera_centre(unrolled.cam_from_world)).norm(), 0,
            1e-9 * kDiagonal);
        bool defined;
        const double roll = roll_deg(view.cam_from_world, recipe.up, &defined);
        if (!defined) continue;
        ASSERT_GE(roll, -30 - 1e-6);
        ASSERT_LE(roll, 20 + 1e-6);
        lo = std::min(lo, roll);
        hi = std::max(hi, roll);
        sum += roll;
        ++n;
    }
    EXPECT_LT(lo, -29);
    EXPECT_GT(hi, 19);
    EXPECT_NEAR(sum / n, -5, 1.0);  // uniform: sd 14.4°, standard error 0.23°
}

TEST(SingleView, DeterministicAndKeyedByNameAndView) {
    const SingleRecipe recipe = recipe_from();
    const std::string name = "bottle_001";
    const std::uint64_t key = object_key(name);
    const auto same = [](const SingleView& a, const SingleView& b) {
        if (a.cam_from_world.R != b.cam_from_world.R || a.cam_from_world.t != b.cam_from_world.t ||
            a.lights.size() != b.lights.size() || a.sky_radiance != b.sky_radiance ||
            a.background_color != b.background_color || a.environment_map != b.environment_map ||
            a.environment_strength != b.environment_strength ||
            a.environment_rotation_rad != b.environment_rotation_rad ||
            a.background_image != b.background_image || a.background_crop01 != b.background_crop01)
            return false;
        for (size_t i = 0; i < a.lights.size(); ++i)
            if (a.lights[i].position_world != b.lights[i].position_world ||
                a.lights[i].edge_u_world != b.lights[i].edge_u_world ||
                a.lights[i].edge_v_world != b.lights[i].edge_v_world ||
                a.lights[i].emission != b.lights[i].emission)
                return false;
        return true;
    };
    const SingleView a = sample_single_view(recipe, kDiagonal, kSeed, key, 17, 3, 5);
    EXPECT_TRUE(same(a, sample_single_view(recipe, kDiagonal, kSeed, key, 17, 3, 5)));
    // The key is the name's: the same name spelled anew gives the same view.
    EXPECT_EQ(object_key(std::string("bottle_") + "001"), key);
    EXPECT_TRUE(same(a, sample_single_view(recipe, kDiagonal, kSeed,
                                           object_key(std::string("bottle_") + "001"), 17, 3, 5)));
    EXPECT_FALSE(same(a, sample_single_view(recipe, kDiagonal, kSeed, key, 18, 3, 5)));
    EXPECT_FALSE(same(a, sample_single_view(recipe, kDiagonal, kSeed + 1, key, 17, 3, 5)));
    EXPECT_FALSE(
        same(a, sample_single_view(recipe, kDiagonal, kSeed, object_key("can_001"), 17, 3, 5)));
    EXPECT_NE(a.cam_from_world.R,
              sample_single_view(recipe, kDiagonal, kSeed, key, 18).cam_from_world.R);

    // FNV-1a 64 of the name's bytes.
    EXPECT_EQ(object_key(""), 0xcbf29ce484222325ULL);
    EXPECT_EQ(object_key("a"), 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(object_key("foobar"), 0x85944171f73967e8ULL);
    EXPECT_NE(object_key("bottle_001"), object_key("bottle_002"));

    // Each purpose has its own stream: other lights do not move the camera.
    const SingleRecipe other_lights =
        recipe_from(R"({"lights": {"count": [4, 6], "type": "point"}})");
    const SingleView b = sample_single_view(other_lights, kDiagonal, kSeed, key, 17, 3, 5);
    EXPECT_EQ(b.cam_from_world.R, a.cam_from_world.R);
    EXPECT_EQ(b.cam_from_world.t, a.cam_from_world.t);
    EXPECT_EQ(b.background_color, a.background_color);
    EXPECT_EQ(b.environment_map, a.environment_map);
}

TEST(SingleView, LightCountsAndPlacement) {
    const SingleRecipe recipe = recipe_from();  // rect, count [1, 3], distance [3, 6] …
    const std::uint64_t key = object_key("duck_001");
    std::set<size_t> counts;
    for (int v = 0; v < kViews; ++v) {
        const SingleView view = sample_single_view(recipe, kDiagonal, kSeed, key, v);
        ASSERT_GE(view.lights.size(), 1u);
        ASSERT_LE(view.lights.size(), 3u);
        counts.insert(view.lights.size());
        for (const ViewLight& l : view.lights) {
            ASSERT_EQ(l.type, LightType::Rect);
            const Vec3 c = rect_centre(l);
            const double d = c.norm() / kDiagonal;
            ASSERT_GE(d, 3 - 1e-9);
            ASSERT_LE(d, 6 + 1e-9);
            const double el = elevation_deg(c, recipe.up);
            ASSERT_GE(el, 15 - 1e-9);
            ASSERT_LE(el, 80 + 1e-9);
            // A square of side size × diagonal, size in [0.5, 1.5].
            const double side = l.edge_u_world.norm();
            ASSERT_NEAR(l.edge_v_world.norm(), side, 1e-9 * side);
            ASSERT_NEAR(l.edge_u_world.dot(l.edge_v_world), 0, 1e-9 * side * side);
            ASSERT_GE(side / kDiagonal, 0.5 - 1e-9);
            ASSERT_LE(side / kDiagonal, 1.5 + 1e-9);
            // The emitting side (edge_u × edge_v) faces the object's centre, square on.
            const Vec3 n = l.edge_u_world.cross(l.edge_v_world).normalized();
            ASSERT_NEAR(n.dot(-c.normalized()), 1.0, 1e-9);
            // Colour in [0.85, 1] per channel; power in [0.2, 0.8]: L·A/d² = π·power·colour.
            const Vec3 e = l.emission * side * side / c.squaredNorm() / M_PI;
            for (int k = 0; k < 3; ++k) {
                ASSERT_GE(e[k], 0.2 * 0.85 - 1e-9);
                ASSERT_LE(e[k], 0.8 + 1e-9);
            }
        }
    }
    EXPECT_EQ(counts, (std::set<size_t>{1, 2, 3}));

    // A count range includes both ends; [0, 0] is no light.
    const SingleRecipe none = recipe_from(R"({"lights": {"count": 0}})");
    EXPECT_TRUE(sample_single_view(none, kDiagonal, kSeed, key, 3).lights.empty());
    const SingleRecipe many = recipe_from(R"({"lights": {"count": [0, 2]}})");
    counts.clear();
    for (int v = 0; v < 300; ++v)
        counts.insert(sample_single_view(many, kDiagonal, kSeed, key, v).lights.size());
    EXPECT_EQ(counts, (std::set<size_t>{0, 1, 2}));
}

TEST(SingleView, PointLightIrradianceIsPiTimesPower) {
    const SingleRecipe recipe = recipe_from(
        R"({"lights": {"type": "point", "count": 2, "power": 0.5, "distance": [3, 6],
                       "color_min": [1, 0.5, 0.25], "color_max": [1, 0.5, 0.25]}})");
    const std::uint64_t key = object_key("can_001");
    for (int v = 0; v < 200; ++v) {
        const SingleView view = sample_single_view(recipe, kDiagonal, kSeed, key, v);
        ASSERT_EQ(view.lights.size(), 2u);
        for (const ViewLight& l : view.lights) {
            ASSERT_EQ(l.type, LightType::Point);
            const double d2 = l.position_world.squaredNorm();
            ASSERT_GE(std::sqrt(d2) / kDiagonal, 3 - 1e-9);
            ASSERT_LE(std::sqrt(d2) / kDiagonal, 6 + 1e-9);
            // I / d² at the centre.
            const Vec3 E = l.emission / d2;
            EXPECT_NEAR(E.x(), M_PI * 0.5 * 1.0, 1e-9);
            EXPECT_NEAR(E.y(), M_PI * 0.5 * 0.5, 1e-9);
            EXPECT_NEAR(E.z(), M_PI * 0.5 * 0.25, 1e-9);
        }
    }
}

// Irradiance at the origin, on a face turned towards the light's centre, from a Lambertian rect
// of radiance L: E = ∫ L cos θ_o cos θ_l / r² dA, by the midpoint rule.
Vec3 rect_irradiance_at_origin(const ViewLight& l) {
    const int n = 64;
    const Vec3 normal_receiver = rect_centre(l).normalized();
    const Vec3 normal_light = l.edge_u_world.cross(l.edge_v_world).normalized();
    const double dA = l.edge_u_world.cross(l.edge_v_world).norm() / (n * n);
    double sum = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const Vec3 p =
                l.position_world + (i + 0.5) / n * l.edge_u_world + (j + 0.5) / n * l.edge_v_world;
            const double r = p.norm();
            const double cos_o = std::max(0.0, normal_receiver.dot(p) / r);
            const double cos_l = std::max(0.0, normal_light.dot(-p) / r);  // emitting side only
            sum += cos_o * cos_l / (r * r) * dA;
        }
    return l.emission * sum;
}

TEST(SingleView, SmallRectIrradianceIsPiTimesPower) {
    const SingleRecipe recipe = recipe_from(
        R"({"lights": {"count": 3, "power": [0.3, 0.3], "size": 0.02,
                       "color_min": [0.9, 0.9, 0.9], "color_max": [0.9, 0.9, 0.9]}})");
    const std::uint64_t key = object_key("teapot_001");
    for (int v = 0; v < 20; ++v) {
        for (const ViewLight& l : sample_single_view(recipe, kDiagonal, kSeed, key, v).lights) {
            // L·A/d² exactly as the light was made …
            const double A = l.edge_u_world.cross(l.edge_v_world).norm();
            const Vec3 approx = l.emission * A / rect_centre(l).squaredNorm();
            EXPECT_NEAR(approx.x(), M_PI * 0.3 * 0.9, 1e-9);
            // … and the integral says the same to a part in 10⁴ (side/d ≤ 1/150).
            const Vec3 E = rect_irradiance_at_origin(l);
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(E[k], M_PI * 0.3 * 0.9, 1e-4);
        }
    }
}

TEST(SingleView, EnvironmentAndBackgroundDraws) {
    const SingleRecipe recipe = recipe_from();
    const std::uint64_t key = object_key("bottle_001");
    // No maps: a constant grey sky in [0.1, 0.4]; constant background colour in [0, 1]³.
    double sky_sum = 0;
    for (int v = 0; v < 1000; ++v) {
        const SingleView view = sample_single_view(recipe, kDiagonal, kSeed, key, v, 0, 4);
        EXPECT_EQ(view.environment_map, -1);
        EXPECT_EQ(view.sky_radiance.x(), view.sky_radiance.y());
        EXPECT_EQ(view.sky_radiance.x(), view.sky_radiance.z());
        EXPECT_GE(view.sky_radiance.x(), 0.1);
        EXPECT_LE(view.sky_radiance.x(), 0.4);
        sky_sum += view.sky_radiance.x();
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(view.background_color[k], 0.0);
            EXPECT_LE(view.background_color[k], 1.0);
        }
        // Not an images background: no image even when the folder has some.
        EXPECT_EQ(view.background_image, -1);
    }
    EXPECT_NEAR(sky_sum / 1000, 0.25, 0.01);

    // Maps: an index among them, a strength in map_strength, a rotation in [0, 2π); no sky.
    SingleRecipe images = recipe_from(
        R"({"environment": {"map_strength": [0.5, 1.5]},
            "background": {"type": "images", "folder": "/bg"}})");
    std::set<int> maps, backgrounds;
    double rot_lo = 10, rot_hi = -10;
    for (int v = 0; v < 1000; ++v) {
        const SingleView view = sample_single_view(images, kDiagonal, kSeed, key, v, 5, 3);
        maps.insert(view.environment_map);
        backgrounds.insert(view.background_image);
        EXPECT_EQ(view.sky_radiance, Vec3::Zero());
        EXPECT_GE(view.environment_strength, 0.5);
        EXPECT_LE(view.environment_strength, 1.5);
        EXPECT_GE(view.environment_rotation_rad, 0.0);
        EXPECT_LT(view.environment_rotation_rad, 2 * M_PI);
        rot_lo = std::min(rot_lo, view.environment_rotation_rad);
        rot_hi = std::max(rot_hi, view.environment_rotation_rad);
        for (int k = 0; k < 2; ++k) {
            EXPECT_GE(view.background_crop01[k], 0.0);
            EXPECT_LT(view.background_crop01[k], 1.0);
        }
    }
    EXPECT_EQ(maps, (std::set<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(backgrounds, (std::set<int>{0, 1, 2}));
    EXPECT_LT(rot_lo, 0.1);
    EXPECT_GT(rot_hi, 2 * M_PI - 0.1);

    // An images background with an empty folder count draws no image.
    EXPECT_EQ(sample_single_view(images, kDiagonal, kSeed, key, 0, 0, 0).background_image, -1);
}

}  // namespace
}  // namespace ov9d
