#include "ov9d/scene/single_view.h"

#include <algorithm>
#include <cmath>

#include "ov9d/core/rng.h"
#include "ov9d/scene/look_at.h"
#include "ov9d/scene/sampling.h"

namespace ov9d {

namespace {

constexpr double kDegree = M_PI / 180.0;

// Area-uniform on the band of the sphere between two elevations: sin(elevation) is uniform.
Vec3 draw_direction(Rng& rng, const Range& elevation_deg, const Vec3& up) {
    const double az_deg = rng.uniform(0, 360);
    const double s = draw(
        rng, Range{std::sin(elevation_deg.lo * kDegree), std::sin(elevation_deg.hi * kDegree)});
    const double el_deg = std::asin(std::clamp(s, -1.0, 1.0)) / kDegree;
    return direction_from_azimuth_elevation(az_deg, el_deg, up);
}

ViewLight draw_light(Rng& rng, const LightsRecipe& recipe, const Vec3& up, double diagonal_mm) {
    ViewLight light;
    light.type = recipe.type;
    const Vec3 dir = draw_direction(rng, recipe.elevation_deg, up);
    const double distance_mm = draw(rng, recipe.distance) * diagonal_mm;
    light.position_world = distance_mm * dir;
    const double power = draw(rng, recipe.power);
    const Vec3 color = draw(rng, recipe.color);
    // `power` is the irradiance E at the object's centre in units where a white Lambertian face
    // reflects E/π = power: a point light gives E = I/d², a small rect facing the centre
    // E ≈ L·A/d² (the exact form factor is a few percent lower for the largest rects).
    const double irradiance = M_PI * power;
    if (recipe.type == LightType::Point) {
        light.emission = irradiance * distance_mm * distance_mm * color;
        return light;
    }
    const double side_mm = draw(rng, recipe.size) * diagonal_mm;
    // A basis orthogonal to the direction, from the camera convention (stable at the poles).
    const RigidTransform light_from_world =
        cam_from_world_look_at(light.position_world, Vec3::Zero(), up);
    const Mat3 world_from_light = light_from_world.R.transpose();
    const Vec3 x = world_from_light.col(0), y = world_from_light.col(1);  // z looks at the object
    // x × y = z (towards the object): the emitting side faces it.
    light.edge_u_world = side_mm * x;
    light.edge_v_world = side_mm * y;
    light.position_world -= 0.5 * (light.edge_u_world + light.edge_v_world);  // corner
    light.emission = irradiance * distance_mm * distance_mm / (side_mm * side_mm) * color;
    return light;
}

}  // namespace

std::uint64_t object_key(std::string_view name) {
    return string_key(name);
}

SingleView sample_single_view(const SingleRecipe& recipe, double diagonal_mm, std::uint64_t seed,
                              std::uint64_t object, int view, int environment_maps,
                              int background_images) {
    SingleView out;
    out.view = view;

    Rng camera_rng(seed, RngPurpose::Camera, object, std::uint64_t(view));
    const Vec3 dir = draw_direction(camera_rng, recipe.elevation_deg, recipe.up_unit());
    const double distance_mm = draw(camera_rng, recipe.distance) * diagonal_mm;
    const double roll_rad = draw(camera_rng, recipe.roll_deg) * kDegree;
    const RigidTransform look =
        cam_from_world_look_at(distance_mm * dir, Vec3::Zero(), recipe.up_unit());
    // Roll about the optical axis keeps the object's centre on it.
    const Mat3 roll = Eigen::AngleAxisd(roll_rad, Vec3::UnitZ()).toRotationMatrix();
    out.cam_from_world = RigidTransform{roll * look.R, roll * look.t};

    Rng light_rng(seed, RngPurpose::Lights, object, std::uint64_t(view));
    const int lights = draw_integer(light_rng, recipe.lights.count);
    for (int i = 0; i < lights; ++i)
        out.lights.push_back(draw_light(light_rng, recipe.lights, recipe.up_unit(), diagonal_mm));

    Rng background_rng(seed, RngPurpose::Background, object, std::uint64_t(view));
    if (environment_maps > 0) {
        out.environment_map = int(background_rng.below(std::uint32_t(environment_maps)));
        out.environment_strength = draw(background_rng, recipe.environment.map_strength);
        out.environment_rotation_rad = background_rng.uniform(0, 2 * M_PI);
    } else {
        out.sky_radiance = Vec3::Constant(draw(background_rng, recipe.environment.radiance));
    }
    out.background_color = draw(background_rng, recipe.background.color);
    if (recipe.background.type == BackgroundType::Images && background_images > 0) {
        out.background_image = int(background_rng.below(std::uint32_t(background_images)));
        // One draw a statement: a call's arguments have no evaluation order in C++ (g++ takes
        // them right to left, clang left to right), and the bytes must not depend on the
        // compiler. y first keeps the datasets g++ builds made.
        const double crop_y = background_rng.uniform();
        const double crop_x = background_rng.uniform();
        out.background_crop01 = Vec2(crop_x, crop_y);
    }
    return out;
}

}  // namespace ov9d
