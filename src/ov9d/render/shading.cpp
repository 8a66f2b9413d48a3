#include "ov9d/render/shading.h"

#include <algorithm>
#include <cmath>

#include "ov9d/render/texture_lookup.h"

namespace ov9d {
namespace {

const Material& default_material() {
    static const Material m;
    return m;
}

const Texture* texture_at(const ShapeBvh& shape, int index) {
    const auto& textures = shape.textures();
    if (index < 0 || index >= int(textures.size())) return nullptr;
    const Texture& t = textures[index];
    return t.texels.empty() ? nullptr : &t;
}

}  // namespace

float roughness_from_phong_exponent(float ns) {
    return 1.0f - std::sqrt(std::clamp(ns, 0.0f, 1000.0f) / 1000.0f);
}

Rgb f0_from_mtl_specular(const Eigen::Vector3f& ks) {
    return 0.08f * ks.cwiseMax(0.0f).cwiseMin(1.0f);
}

ShadingPoint shade(const ShapeBvh& shape, const SurfaceHit& hit,
                   const RigidTransform& cam_from_model,
                   const std::vector<Material>* instance_materials) {
    const auto& materials = instance_materials ? *instance_materials : shape.materials();
    const Material& m = (hit.material >= 0 && hit.material < int(materials.size()))
                            ? materials[hit.material]
                            : default_material();
    ShadingPoint sp;
    sp.p = cam_from_model * hit.p_model;
    sp.p_shadow = cam_from_model * hit.p_shadow_model;
    sp.ng = cam_from_model.R * hit.ng_model;
    sp.ns = cam_from_model.R * hit.ns_model;

    Rgb base = m.base_color_factor.head<3>();
    if (const Texture* tex = texture_at(shape, m.base_color_texture))
        base = base.cwiseProduct(texture_bilinear_srgb(*tex, hit.uv).head<3>());
    float metallic = m.metallic, roughness = m.roughness;
    if (const Texture* tex = texture_at(shape, m.metallic_roughness_texture)) {
        // glTF: roughness in G, metalness in B, linear.
        Eigen::Vector4f mr = texture_bilinear(*tex, hit.uv);
        roughness *= mr.y();
        metallic *= mr.z();
    }
    sp.bsdf.base_color = base.cwiseMax(0.0f).cwiseMin(1.0f);
    sp.bsdf.metallic = std::clamp(metallic, 0.0f, 1.0f);
    sp.bsdf.roughness = std::clamp(roughness, 0.0f, 1.0f);
    sp.bsdf.f0 = gltf_f0(sp.bsdf.base_color, sp.bsdf.metallic);
    sp.bsdf.specular_weight = std::clamp(m.specular_weight, 0.0f, 1.0f);
    if (m.specular.maxCoeff() > 0.0f) {
        sp.bsdf.f0 = f0_from_mtl_specular(m.specular);
        sp.bsdf.roughness = roughness_from_phong_exponent(m.shininess);
    }
    sp.emission = m.emission.cwiseMax(0.0f);

    if (const Texture* tex = texture_at(shape, m.normal_texture)) {
        const Vec3 dpdu = cam_from_model.R * hit.dpdu_model;
        Vec3 t = dpdu - sp.ns * sp.ns.dot(dpdu);
        if (t.squaredNorm() > 1e-24) {
            t.normalize();
            // Tangent-space normal: +x along u, +y towards the image's top (−v), +z out.
            Vec3 b = sp.ns.cross(t);
            if (hit.dpdv_model.squaredNorm() > 0 && b.dot(cam_from_model.R * hit.dpdv_model) > 0)
                b = -b;
            Eigen::Vector4f c = texture_bilinear(*tex, hit.uv);
            Vec3 n_tangent(2.0 * c.x() - 1.0, 2.0 * c.y() - 1.0, 2.0 * c.z() - 1.0);
            Vec3 n = n_tangent.x() * t + n_tangent.y() * b + n_tangent.z() * sp.ns;
            if (n.squaredNorm() > 1e-24 && n.allFinite()) sp.ns = n.normalized();
        }
    }
    return sp;
}

}  // namespace ov9d
