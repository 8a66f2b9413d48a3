// The surface model: Lambert diffuse plus a GGX microfacet lobe with height-correlated Smith
// shadowing, combined so that no surface reflects more than it receives:
//   f = F(n·ωo) · f_ggx(F = 1) + (1 − F(n·ωo)) · (1 − metallic) · base / π,
// F Schlick's Fresnel with F0 = mix(0.04, base, metallic) (or MTL's Ks). White GGX reflects at
// most 1 (shadowing only loses energy) and Lambert exactly 1, so the mix is ≤ 1 per channel.
// Where the shading normal would mirror ωo below the geometric surface (a silhouette), the GGX
// lobe turns about specular_normal and the Lambert lobe about reflection_normal, weighed by
// bump_shadowing; F keeps the shading normal.
#pragma once

#include "ov9d/core/transform.h"
#include "ov9d/render/color.h"

namespace ov9d {

struct BsdfParams {
    Rgb base_color{0.8f, 0.8f, 0.8f};  // linear
    float metallic = 0.0f;
    float roughness = 1.0f;        // perceptual (glTF); α = roughness²
    Rgb f0{0.04f, 0.04f, 0.04f};   // normal-incidence reflectance of the specular lobe
    float specular_weight = 1.0f;  // scales F (KHR_materials_specular); 0 = pure Lambert
};

// F0 as glTF's metallic-roughness model defines it.
inline Rgb gltf_f0(const Rgb& base, float metallic) {
    return Rgb::Constant(0.04f) * (1.0f - metallic) + base * metallic;
}

// The normal the specular lobe turns about: the shading normal `n`, unless the mirror image of
// `wo` about it would leave less than min(0.9 ng·ωo, 0.01) above the geometric surface, as on the
// silhouette of a smooth-shaded coarse mesh, where the shading normal faces away from the viewer.
// Then it is the half vector between ωo and the nearest direction that keeps that clearance, so
// the lobe reflects along the surface instead of into it (Keller et al. 2017, "The Iray light
// transport simulation and rendering system"). All unit; `ng` on the viewer's side.
Vec3 specular_normal(const Vec3& n, const Vec3& ng, const Vec3& wo);

// The normal the diffuse lobe turns about, under the same condition: `n` tilted towards `ng`, in
// its own azimuth about `ng`, just far enough that the mirror image of `wo` keeps the clearance
// (of two such tilts, the one nearer `n`), so the viewer sees the lobe from its front. Cycles 3.x
// adjusts its diffuse closures' normal so (and its glossy ones too; here the glossy lobe keeps
// specular_normal, whose image of fuze's material was the closer to Blender's and the less noisy
// of the two). Without it a smooth-shaded mesh's silhouette came out darker here than in Blender
// 3.4's render of the same Lambert surface. All unit; `ng` on the viewer's side.
Vec3 reflection_normal(const Vec3& n, const Vec3& ng, const Vec3& wo);

// Chiang, Li and Burley 2019 ("Taming the shadow terminator"): the share of light from `wi`
// that a surface shaded with `n_lobe` keeps where its true normal is `n`, in [0, 1]: 1 where `wi`
// lights n at least as squarely as the tilt predicts, falling smoothly to 0 where it grazes n.
// The diffuse lobe takes it where reflection_normal tilted its normal, so that light `n` barely
// sees does not arrive at the raised normal's full cosine (Cycles 3.x weighs its diffuse
// closures so wherever their normal is not the shading normal).
double bump_shadowing(const Vec3& n, const Vec3& n_lobe, const Vec3& wi);

struct BsdfSample {
    Vec3 wi;           // world (camera-frame) direction, unit
    Rgb weight;        // f · |cos θi| / pdf
    double pdf = 0.0;  // solid angle
};

class Bsdf {
  public:
    // `n` is the shading normal, `ng` the geometric one; both unit, camera frame. `wo` points
    // away from the surface (towards the viewer).
    Bsdf(const BsdfParams& params, const Vec3& n, const Vec3& ng, const Vec3& wo);

    // f(ωo, ωi) · cos θi about each lobe's normal (0 below it). Directions below the geometric
    // surface but above those normals are evaluated too: whether light arrives from there
    // is the shadow ray's to say (shadow_terminator.h).
    Rgb eval(const Vec3& wi) const;
    // The density sample() draws ωi with: 0 below the geometric surface, which it never leaves
    // towards, so such light is found by light sampling alone.
    double pdf(const Vec3& wi) const;
    // `u_lobe` picks the lobe; `u` the direction in it. Returns false if no direction.
    bool sample(double u_lobe, const Vec2& u, BsdfSample* s) const;
    // The diffuse lobe's normal (reflection_normal of the shading normal turned to the viewer's
    // side), which light choice bounds its cosines with.
    const Vec3& normal() const { return n_diffuse_; }
    // Whether sample() ever takes the specular lobe (false for a Lambert-only surface).
    bool has_specular_lobe() const { return p_specular_ > 0; }

  private:
    // The specular lobe's frame (about specular_normal).
    Vec3 to_local(const Vec3& v) const { return {v.dot(t_), v.dot(b_), v.dot(n_spec_)}; }
    Vec3 to_world(const Vec3& v) const { return v.x() * t_ + v.y() * b_ + v.z() * n_spec_; }
    double ggx_d(const Vec3& h) const;
    double lambda(const Vec3& w) const;
    bool same_side(const Vec3& wi) const;
    Vec3 sample_cosine(const Vec2& u) const;  // the Lambert lobe, about n_diffuse_

    Vec3 n_, n_diffuse_, ng_;
    Vec3 n_spec_ = Vec3::Zero(), t_ = Vec3::Zero(), b_ = Vec3::Zero();  // set for a specular lobe
    bool raised_ = false;     // n_diffuse_ is not n_: the diffuse lobe takes bump_shadowing
    Vec3 wo_ = Vec3::Zero();  // in the specular frame
    double lambda_wo_ = 0;    // Smith's Λ(ωo), shared by every eval and pdf
    Rgb diffuse_;             // (1 − F(n·ωo)) (1 − metallic) base / π
    Rgb specular_;            // F(n·ωo)
    double alpha_ = 1.0;
    double p_specular_ = 0.5;
};

}  // namespace ov9d
