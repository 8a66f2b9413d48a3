// From a surface hit and its material to what the integrator needs: BSDF parameters, the
// shading normal (normal map applied) and emitted radiance, in the camera frame.
#pragma once

#include "ov9d/render/bsdf.h"
#include "ov9d/render/shape_bvh.h"

namespace ov9d {

struct ShadingPoint {
    Vec3 p;         // camera frame, mm
    Vec3 p_shadow;  // where shadow rays start: p lifted onto the smooth surface (SurfaceHit)
    Vec3 ng;        // geometric normal, unit
    Vec3 ns;        // shading normal, unit
    BsdfParams bsdf;
    Rgb emission = Rgb::Zero();
};

// `hit` in the model frame of an instance placed by cam_from_model; `materials` in place of the
// shape's own when given (RenderInstance::materials).
ShadingPoint shade(const ShapeBvh& shape, const SurfaceHit& hit,
                   const RigidTransform& cam_from_model,
                   const std::vector<Material>* materials = nullptr);

// OBJ/MTL's Phong terms on the metallic-roughness model the way Blender's OBJ importer maps them
// (so renders compare with BlenderProc's): a dielectric with specular = Ks, i.e. F0 = 0.08·Ks,
// and roughness = 1 − √(Ns / 1000). Scans exported by MeshLab carry `Ks 1, Ns 0`: a rough,
// mildly specular dielectric, not a mirror.
float roughness_from_phong_exponent(float ns);
Rgb f0_from_mtl_specular(const Eigen::Vector3f& ks);

}  // namespace ov9d
