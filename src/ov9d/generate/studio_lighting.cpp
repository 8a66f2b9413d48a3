#include "ov9d/generate/studio_lighting.h"

#include <cmath>

namespace ov9d {

RectLight studio_top_light(const Vec3& centre_world, double diag_mm,
                           const RigidTransform& cam_from_world) {
    const Vec3 corner_world = centre_world + Vec3(-diag_mm / 2, 3 * diag_mm, -diag_mm / 2);
    RectLight light;  // x × z = −y: the emitting side faces down, towards the object
    light.corner = cam_from_world * corner_world;
    light.edge_u = cam_from_world.rotate(diag_mm * Vec3::UnitX());
    light.edge_v = cam_from_world.rotate(diag_mm * Vec3::UnitZ());
    light.radiance = Rgb::Constant(float(9 * M_PI * (1 - kStudioSkyRadiance)));
    return light;
}

}  // namespace ov9d
