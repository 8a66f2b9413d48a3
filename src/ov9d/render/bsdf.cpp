#include "ov9d/render/bsdf.h"

#include <algorithm>
#include <cmath>

namespace ov9d {
namespace {

// An orthonormal basis around a unit vector (Duff et al. 2017's branchless construction).
void basis(const Vec3& n, Vec3* t, Vec3* b) {
    const double sign = std::copysign(1.0, n.z());
    const double a = -1.0 / (sign + n.z());
    const double c = n.x() * n.y() * a;
    *t = Vec3(1.0 + sign * n.x() * n.x() * a, sign * c, -sign * n.x());
    *b = Vec3(c, sign + n.y() * n.y() * a, -n.y());
}

// (cos 2πu, sin 2πu) in single precision: a sampled direction needs no more, and the float pair
// costs a fraction of the double one (every bounce draws one).
Eigen::Vector2d circle_point(double u) {
    const float phi = float(2.0 * M_PI * u);
    return {std::cos(phi), std::sin(phi)};
}

}  // namespace

double bump_shadowing(const Vec3& n, const Vec3& n_lobe, const Vec3& wi) {
    const double denominator = n_lobe.dot(wi) * n.dot(n_lobe);
    if (!(denominator > 0)) return 0.0;
    const double g = n.dot(wi) / denominator;
    if (g >= 1.0) return 1.0;
    if (g <= 0.0) return 0.0;
    return g + g * g - g * g * g;  // C¹ at g = 1
}

Vec3 specular_normal(const Vec3& n, const Vec3& ng, const Vec3& wo) {
    const Vec3 mirror = 2.0 * n.dot(wo) * n - wo;
    const double clearance = std::min(0.9 * ng.dot(wo), 0.01);
    if (mirror.dot(ng) >= clearance) return n;
    // The mirror direction raised to the clearance, its heading along the surface kept.
    const Vec3 along = mirror - mirror.dot(ng) * ng;
    const double length = along.norm();
    if (!(length > 1e-12) || !(clearance > 0)) return ng;
    const Vec3 raised = std::sqrt(1.0 - clearance * clearance) * (along / length) + clearance * ng;
    return (wo + raised).normalized();
}

Vec3 reflection_normal(const Vec3& n, const Vec3& ng, const Vec3& wo) {
    const double clearance = std::min(0.9 * ng.dot(wo), 0.01);
    // How far above the surface the mirror image of ωo about m leaves.
    auto mirror_height = [&](const Vec3& m) { return 2.0 * m.dot(wo) * m.dot(ng) - wo.dot(ng); };
    if (mirror_height(n) >= clearance) return n;
    // m = sx·x + sz·ng, x the unit direction of n's part along the surface: n tilted towards ng
    // in its own azimuth. With q = sz², mirror_height(m) = clearance squares to
    // a·q² − c·q + (clearance + iz)²/4 = 0; squaring admits a root of the opposite sign, which
    // the height itself rules out.
    const Vec3 along = n - n.dot(ng) * ng;
    const double length = along.norm();
    if (!(length > 1e-12) || !(clearance > 0)) return ng;
    const Vec3 x = along / length;
    const double ix = wo.dot(x), iz = wo.dot(ng);
    const double a = ix * ix + iz * iz;
    const double b = std::sqrt(std::max(0.0, ix * ix * (a - clearance * clearance)));
    const double c = a + clearance * iz;
    Vec3 closest = ng;  // the fallback: ng mirrors ωo at its own height, above the clearance
    double closest_cos = -2.0;
    for (const double q : {(c + b) / (2.0 * a), (c - b) / (2.0 * a)}) {
        if (!(q > 0.0 && q <= 1.0)) continue;
        const Vec3 m = std::sqrt(1.0 - q) * x + std::sqrt(q) * ng;
        if (!(std::abs(mirror_height(m) - clearance) < 1e-9)) continue;
        if (m.dot(n) > closest_cos) closest = m, closest_cos = m.dot(n);
    }
    return closest;
}

Bsdf::Bsdf(const BsdfParams& p, const Vec3& n, const Vec3& ng, const Vec3& wo) : ng_(ng) {
    // Shade from the side the viewer is on: flip both normals to face ωo.
    n_ = n;
    if (ng_.dot(wo) < 0) ng_ = -ng_;
    if (n_.dot(ng_) < 0) n_ = -n_;
    n_diffuse_ = reflection_normal(n_, ng_, wo);
    raised_ = n_diffuse_ != n_;
    // Schlick's Fresnel at the shading normal, as a shading-normal-only renderer weighs it.
    const float x = 1.0f - std::clamp(static_cast<float>(n_.dot(wo)), 0.0f, 1.0f);
    const float x2 = x * x;
    specular_ =
        (p.f0 + (Rgb::Ones() - p.f0) * (x2 * x2 * x)) * std::clamp(p.specular_weight, 0.0f, 1.0f);
    diffuse_ = (Rgb::Ones() - specular_).cwiseProduct(p.base_color) *
               ((1.0f - std::clamp(p.metallic, 0.0f, 1.0f)) / float(M_PI));
    const double roughness = std::clamp(double(p.roughness), 0.03, 1.0);
    alpha_ = roughness * roughness;
    const double ws = luminance(specular_), wd = luminance(diffuse_) * M_PI;
    // A lobe that reflects nothing gets no samples (a Lambert-only or a metallic surface);
    // otherwise each keeps at least 5%, for the directions the other's shape misses.
    if (!(ws > 0) || !(wd > 0))
        p_specular_ = ws > 0 ? 1.0 : wd > 0 ? 0.0 : 0.5;
    else
        p_specular_ = std::clamp(ws / (ws + wd), 0.05, 0.95);
    // The specular lobe's frame, ωo in it and Smith's Λ(ωo) serve that lobe alone: a Lambert
    // surface (most of a room's bounces) skips them, and eval, pdf and sample never read them.
    if (p_specular_ > 0) {
        n_spec_ = specular_normal(n_, ng_, wo);
        basis(n_spec_, &t_, &b_);
        wo_ = to_local(wo);
        if (wo_.z() < 1e-6) wo_.z() = 1e-6;  // only when ωo lies in the geometric surface
        wo_.normalize();
        lambda_wo_ = lambda(wo_);
    }
}

double Bsdf::ggx_d(const Vec3& h) const {
    const double a2 = alpha_ * alpha_;
    const double c2 = h.z() * h.z();
    const double d = c2 * (a2 - 1.0) + 1.0;
    return a2 / (M_PI * d * d);
}

double Bsdf::lambda(const Vec3& w) const {
    const double c2 = w.z() * w.z();
    if (c2 >= 1.0) return 0.0;
    const double tan2 = (1.0 - c2) / c2;
    return 0.5 * (std::sqrt(1.0 + alpha_ * alpha_ * tan2) - 1.0);
}

bool Bsdf::same_side(const Vec3& wi) const {
    // Sampled directions must leave on the viewer's side of the geometric surface: below it,
    // the next ray would start inside the object.
    return wi.dot(ng_) > 0;
}

Rgb Bsdf::eval(const Vec3& wi_world) const {
    // No test against the geometric surface here: light the shading normal faces but the facet
    // does not (a coarse mesh's terminator) reaches the point if the shadow ray, which starts on
    // the smooth surface, finds it unoccluded; a closed surface's other side occludes real leaks.
    const double cos_diffuse = wi_world.dot(n_diffuse_);
    Rgb f = cos_diffuse > 0
                ? Rgb(diffuse_ * float(cos_diffuse *
                                       (raised_ ? bump_shadowing(n_, n_diffuse_, wi_world) : 1.0)))
                : Rgb::Zero();
    if (!(p_specular_ > 0)) return f;
    const Vec3 wi = to_local(wi_world);
    if (wi.z() <= 0) return f;
    Vec3 h = wo_ + wi;
    if (h.squaredNorm() > 0) {
        h.normalize();
        const double g2 = 1.0 / (1.0 + lambda_wo_ + lambda(wi));
        const double spec = ggx_d(h) * g2 / (4.0 * wo_.z());  // × cos θi / cos θi
        f += specular_ * float(spec);
    }
    return f;
}

double Bsdf::pdf(const Vec3& wi_world) const {
    if (!same_side(wi_world)) return 0.0;
    const double pdf_diffuse = std::max(0.0, wi_world.dot(n_diffuse_)) / M_PI;
    if (!(p_specular_ > 0)) return pdf_diffuse;  // 0 · pdf_spec + 1 · pdf_diffuse, bit for bit
    const Vec3 wi = to_local(wi_world);
    double pdf_spec = 0.0;
    Vec3 h = wo_ + wi;
    if (wi.z() > 0 && h.squaredNorm() > 0) {
        h.normalize();
        // Visible-normal sampling: D_wo(h) / (4 ωo·h) = G1(ωo) D(h) / (4 cos θo).
        pdf_spec = ggx_d(h) / ((1.0 + lambda_wo_) * 4.0 * wo_.z());
    }
    return p_specular_ * pdf_spec + (1.0 - p_specular_) * pdf_diffuse;
}

Vec3 Bsdf::sample_cosine(const Vec2& u) const {
    // Malley's method about the diffuse lobe's normal, in a frame of its own when there is no
    // specular lobe's to share or that lobe turned away from it.
    const double r = std::sqrt(u.x());
    const Eigen::Vector2d c = circle_point(u.y());
    const Vec3 local(r * c.x(), r * c.y(), std::sqrt(std::max(0.0, 1.0 - u.x())));
    if (p_specular_ > 0 && n_spec_ == n_diffuse_) return to_world(local);
    Vec3 t, b;
    basis(n_diffuse_, &t, &b);
    return local.x() * t + local.y() * b + local.z() * n_diffuse_;
}

bool Bsdf::sample(double u_lobe, const Vec2& u, BsdfSample* s) const {
    Vec3 wi;
    if (u_lobe < p_specular_) {
        // Heitz 2018: sample the GGX distribution of visible normals.
        Vec3 vh = Vec3(alpha_ * wo_.x(), alpha_ * wo_.y(), wo_.z()).normalized();
        const double len2 = vh.x() * vh.x() + vh.y() * vh.y();
        Vec3 t1 = len2 > 0 ? Vec3(-vh.y(), vh.x(), 0) / std::sqrt(len2) : Vec3(1, 0, 0);
        Vec3 t2 = vh.cross(t1);
        const double r = std::sqrt(u.x());
        const Eigen::Vector2d c = circle_point(u.y());
        double p1 = r * c.x(), p2 = r * c.y();
        const double sv = 0.5 * (1.0 + vh.z());
        p2 = (1.0 - sv) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + sv * p2;
        Vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
        Vec3 h = Vec3(alpha_ * nh.x(), alpha_ * nh.y(), std::max(1e-9, nh.z())).normalized();
        wi = 2.0 * wo_.dot(h) * h - wo_;
        if (wi.z() <= 0) return false;
        s->wi = to_world(wi).normalized();
    } else {
        s->wi = sample_cosine(u).normalized();
    }
    s->pdf = pdf(s->wi);
    if (!(s->pdf > 0)) return false;
    s->weight = eval(s->wi) / float(s->pdf);
    return s->weight.allFinite();
}

}  // namespace ov9d
