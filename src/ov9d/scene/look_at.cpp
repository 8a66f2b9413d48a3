#include "ov9d/scene/look_at.h"

#include <cmath>

#include "ov9d/core/error.h"

namespace ov9d {

namespace {

// The world axis with the smallest |axis · d|; the first on a tie, so the choice never depends
// on rounding noise between equally good axes.
Vec3 least_aligned_axis(const Vec3& d) {
    int best = 0;
    for (int k = 1; k < 3; ++k)
        if (std::abs(d[k]) < std::abs(d[best])) best = k;
    return Vec3::Unit(best);
}

}  // namespace

RigidTransform cam_from_world_look_at(const Vec3& eye_world, const Vec3& target_world,
                                      const Vec3& up_world) {
    if (!eye_world.allFinite() || !target_world.allFinite() || !up_world.allFinite())
        throw Error("", "look-at camera: eye, target and up must be finite");
    const Vec3 view = target_world - eye_world;
    if (!(view.norm() > 0)) throw Error("", "look-at camera: eye and target coincide");
    if (!(up_world.norm() > 0)) throw Error("", "look-at camera: up vector is zero");

    const Vec3 z_cam = view.normalized();
    // Parallel means the cross product has lost most of its digits; 1e-9 of the up vector's
    // length is far below any intended tilt (a 1e-9 rad view offset).
    Vec3 x_cam = z_cam.cross(up_world.normalized());
    if (x_cam.norm() < 1e-9) x_cam = z_cam.cross(least_aligned_axis(z_cam));
    x_cam.normalize();
    // y = z × x keeps the frame right-handed, and points down: away from up.
    const Vec3 y_cam = z_cam.cross(x_cam);

    // The rows of cam_from_world are the camera axes in world coordinates.
    RigidTransform cam_from_world;
    cam_from_world.R.row(0) = x_cam.transpose();
    cam_from_world.R.row(1) = y_cam.transpose();
    cam_from_world.R.row(2) = z_cam.transpose();
    // 0 − x rather than −x: no negative zeros in the JSON of an eye on an axis.
    cam_from_world.t = Vec3::Zero() - cam_from_world.R * eye_world;
    return cam_from_world;
}

Vec3 direction_from_azimuth_elevation(double az_deg, double el_deg, const Vec3& up) {
    if (!std::isfinite(az_deg) || !std::isfinite(el_deg) || !up.allFinite() || !(up.norm() > 0))
        throw Error("", "azimuth/elevation direction: angles must be finite and up non-zero");
    const Vec3 u = up.normalized();
    const Vec3 ref = least_aligned_axis(u);
    const Vec3 a = (ref - ref.dot(u) * u).normalized();
    // b = u × a: a turned by +90° about u (right-handed, counter-clockwise from u's tip).
    const Vec3 b = u.cross(a);
    const double az = az_deg * M_PI / 180.0, el = el_deg * M_PI / 180.0;
    return (std::cos(el) * (std::cos(az) * a + std::sin(az) * b) + std::sin(el) * u).normalized();
}

}  // namespace ov9d
