// From a surface hit and its material to what the integrator needs: BSDF parameters, the
// shading normal (normal map applied) and emitted radiance, in the camera frame.
#pragma once

#include "ov9d/render/bsdf.h"
#include "ov9d/render/shape_bvh.h"

namespace ov9d {

struct ShadingPoint {
    Vec3 p;   // camera frame, mm
    Vec3 ng;  // geometric normal, unit
    Vec3 ns;  // shading normal, unit
    BsdfParams bsdf;
    Rgb emission = Rgb::Zero();
};

// `hit` in the model frame of an instance placed by cam_from_model.
ShadingPoint shade(const ShapeBvh& shape, const SurfaceHit& hit,
                   const RigidTransform& cam_from_model);

// OBJ/MTL's Phong terms on the metallic-roughness model: Ks becomes the specular F0 (a
// dielectric's; MTL has no metals), Ns the roughness through the Blinn–Phong ↔ Beckmann
// correspondence α = √(2 / (Ns + 2)).
float roughness_from_phong_exponent(float ns);

}  // namespace ov9d
