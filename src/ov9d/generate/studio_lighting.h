// The lighting of one object on its own (render frame's frame, the annotation previews): a grey
// sky that fills the shadows, and one square light above the object, facing down.
#pragma once

#include "ov9d/core/transform.h"
#include "ov9d/render/lights.h"

namespace ov9d {

// Constant environment radiance of the grey sky.
constexpr float kStudioSkyRadiance = 0.3f;

// A square light of side `diag_mm` (the object's bbox diagonal), 3 diagonals above
// `centre_world` along +y (OmniObject3D's up), in the camera frame of `cam_from_world`.
// Radiance: a small source of area A at height h gives E ≈ L·A/h² = L/9 on a face looking up,
// and the sky gives E = π·L_sky. A white Lambertian face reflects E/π, so L = 9π(1 − L_sky)
// makes light and sky sum to about 1 (the square's exact form factor is 3.6 % below the
// small-source value, close enough for "reasonably exposed").
RectLight studio_top_light(const Vec3& centre_world, double diag_mm,
                           const RigidTransform& cam_from_world);

}  // namespace ov9d
