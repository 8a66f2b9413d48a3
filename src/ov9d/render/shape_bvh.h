// One object's geometry as the renderer holds it: an Embree BVH built once, in the model frame,
// and reused by every frame through instances. Triangle meshes (canonical models) and analytic
// spheres (exact test scenes, furnaces) share the interface.
#pragma once

#include <embree3/rtcore.h>

#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"
#include "ov9d/render/embree_device.h"

namespace ov9d {

// Where a ray met a shape, in the shape's model frame.
struct SurfaceHit {
    double t = 0.0;               // ray parameter (the ray's direction need not be unit length)
    Vec3 p_model = Vec3::Zero();  // hit point
    Vec3 p_shadow_model = Vec3::Zero();  // where shadow rays start (shadow_terminator.h); = p_model
                                         // on flat-shaded triangles and spheres
    Vec3 ng_model;                   // geometric normal, unit, as wound (not flipped to the ray)
    Vec3 ns_model;                   // shading normal, unit (= ng without vertex normals)
    Eigen::Vector2f uv{0, 0};        // texture coordinates (Mesh convention), 0 without UVs
    Vec3 dpdu_model = Vec3::Zero();  // ∂p/∂u and ∂p/∂v, for normal maps (zero without UVs)
    Vec3 dpdv_model = Vec3::Zero();
    int material = 0;  // index into materials()
    int prim = -1;
    bool refined = true;  // false: t and barycentrics are Embree's float ones (a graze)
};

class ShapeBvh {
  public:
    // A canonical mesh (positions in mm, model frame). `mesh` must outlive the ShapeBvh.
    ShapeBvh(const EmbreeDevice& device, const Mesh& mesh);
    // A sphere of `radius_mm` centred at the model origin with one material.
    ShapeBvh(const EmbreeDevice& device, double radius_mm, const Material& material);
    ~ShapeBvh();
    ShapeBvh(const ShapeBvh&) = delete;
    ShapeBvh& operator=(const ShapeBvh&) = delete;

    RTCScene scene() const { return scene_; }
    bool is_sphere() const { return mesh_ == nullptr; }
    const Mesh* mesh() const { return mesh_; }
    const std::vector<Material>& materials() const;
    const std::vector<Texture>& textures() const;
    // Axis-aligned bounds in the model frame.
    const Vec3& bbox_min() const { return bbox_min_; }
    const Vec3& bbox_max() const { return bbox_max_; }

    // The hit of the ray (model frame) on primitive `prim`, which Embree reported at t_hint with
    // barycentrics (u, v): refined in double precision where the double test accepts it. A graze
    // Embree's float test caught and the double test rejects keeps Embree's t, u and v (refined
    // false): the surface is there to float precision, and every pass must see the same hit.
    SurfaceHit refine_hit(const Vec3& org_model, const Vec3& dir_model, int prim, float u, float v,
                          double t_hint) const;

  private:
    void finish(const EmbreeDevice& device);
    SurfaceHit sphere_hit(const Vec3& o, const Vec3& d, double t_hint) const;
    SurfaceHit triangle_hit(const Vec3& o, const Vec3& d, int prim, float u, float v,
                            double t_hint) const;

    RTCScene scene_ = nullptr;
    const Mesh* mesh_ = nullptr;
    double radius_mm_ = 0.0;
    std::vector<Material> sphere_materials_;
    Vec3 bbox_min_ = Vec3::Zero(), bbox_max_ = Vec3::Zero();
};

}  // namespace ov9d
