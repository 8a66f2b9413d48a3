#include "ov9d/render/lights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ov9d/core/error.h"

namespace ov9d {

namespace {

// The share of every choice spread evenly over the lights that can reach the point: the estimate
// knows no occluders.
constexpr double kUniformShare = 0.05;
// What a constant environment's estimate keeps (see estimate()).
constexpr double kConstantEnvironmentShare = 0.25;

}  // namespace

LightSet::LightSet(const FrameScene& scene, std::vector<PointLight> points, const Environment& env)
    : scene_(scene), points_(std::move(points)), env_(env) {
    const auto& rects = scene.rect_lights();
    rect_entry_.assign(rects.size(), -1);
    for (size_t i = 0; i < rects.size(); ++i) {
        const RectLight& r = rects[i];
        if (!r.radiance.allFinite() || r.radiance.minCoeff() < 0)
            throw Error("render", "rectangle light " + std::to_string(i) +
                                      " has a negative or non-finite radiance");
        if (!(luminance(r.radiance) > 0)) continue;
        rect_entry_[i] = int(entries_.size());
        Entry e{Kind::Rect, int(i)};
        e.centre = r.corner + 0.5 * (r.edge_u + r.edge_v);
        e.normal = r.normal();
        e.size = r.area();
        e.radius = 0.5 * (r.edge_u + r.edge_v).norm();
        e.luminance = luminance(r.radiance);
        e.two_sided = r.two_sided;
        entries_.push_back(e);
    }
    for (size_t i = 0; i < points_.size(); ++i) {
        const PointLight& pl = points_[i];
        if (!pl.intensity.allFinite() || pl.intensity.minCoeff() < 0 || !pl.position.allFinite())
            throw Error("render", "point light " + std::to_string(i) + " is not finite");
        if (!(luminance(pl.intensity) > 0)) continue;
        Entry e{Kind::Point, int(i)};
        e.centre = pl.position;
        e.luminance = luminance(pl.intensity);
        entries_.push_back(e);
    }
    add_emissive_triangles(scene);
    if (!env.is_black() && env.mean_luminance() > 0) {
        env_entry_ = int(entries_.size());
        Entry e{Kind::Environment};
        e.luminance = env.mean_luminance();
        entries_.push_back(e);
    }
}

// Emissive triangles of every instance, as one entry of the choice: by power among themselves.
// Their emission is read from the materials shading reads (the instance's own, if it has them).
void LightSet::add_emissive_triangles(const FrameScene& scene) {
    emissive_index_.resize(scene.instances().size());
    std::vector<double> tri_power;
    for (size_t i = 0; i < scene.instances().size(); ++i) {
        const RenderInstance& inst = scene.instances()[i];
        const std::vector<Material>& materials =
            inst.materials ? *inst.materials : inst.shape->materials();
        bool any = false;
        for (const Material& m : materials) any |= m.emission.maxCoeff() > 0;
        if (!any) continue;
        const Mesh* mesh = inst.shape->mesh();
        if (!mesh) {
            unsampled_emitters_ = true;
            continue;
        }
        emissive_index_[i].assign(mesh->triangles.size(), -1);
        for (size_t t = 0; t < mesh->triangles.size(); ++t) {
            int mi = mesh->triangle_materials.empty() ? 0 : mesh->triangle_materials[t];
            if (mi < 0 || mi >= int(materials.size())) continue;
            const Rgb e = materials[mi].emission;
            if (!(e.maxCoeff() > 0)) continue;
            const auto& tri = mesh->triangles[t];
            EmissiveTriangle et;
            et.instance = int(i);
            et.prim = int(t);
            et.p0 = inst.cam_from_model * mesh->positions[tri[0]].cast<double>();
            et.e1 = inst.cam_from_model * mesh->positions[tri[1]].cast<double>() - et.p0;
            et.e2 = inst.cam_from_model * mesh->positions[tri[2]].cast<double>() - et.p0;
            et.emission = e;
            et.area = 0.5 * et.e1.cross(et.e2).norm();
            et.unit_normal = et.e1.cross(et.e2).normalized();
            if (!(et.area > 0) || !(luminance(e) > 0)) continue;
            emissive_index_[i][t] = int(emissive_.size());
            emissive_.push_back(et);
            tri_power.push_back(luminance(e) * et.area * M_PI);
        }
    }
    if (emissive_.empty()) return;
    emissive_choice_ = Distribution1D(tri_power);
    Entry group{Kind::Emissive};
    for (const EmissiveTriangle& t : emissive_) {
        const double w = luminance(t.emission) * t.area;
        group.luminance += w;
        group.centre += w * (t.p0 + (t.e1 + t.e2) / 3.0);
    }
    group.centre /= group.luminance;
    for (const EmissiveTriangle& t : emissive_)
        for (const Vec3& q : {t.p0, Vec3(t.p0 + t.e1), Vec3(t.p0 + t.e2)})
            group.size = std::max(group.size, (q - group.centre).squaredNorm());
    emissive_entry_ = int(entries_.size());
    entries_.push_back(group);
}

namespace {

// A bound on the largest cosine to n over a light seen in the unit direction `to_centre` with
// angular radius asin(sin_radius): cos(θc − r) ≤ cos θc + sin r, clamped to [0, 1]. Cheap, and 0
// only for a light wholly below the horizon, which is all the choice needs.
double facing(const Vec3& n, const Vec3& to_centre, double sin_radius) {
    return std::clamp(n.dot(to_centre) + sin_radius, 0.0, 1.0);
}

}  // namespace

double LightSet::estimate(const Entry& e, const Receiver& at, bool* reachable) const {
    const bool oriented = at.n.squaredNorm() > 0;
    *reachable = true;
    switch (e.kind) {
        case Kind::Rect: {
            const Vec3 d = at.p - e.centre;
            const double height = d.dot(e.normal);  // > 0 on the side it emits towards
            if (!e.two_sided && !(height > 0)) {
                *reachable = false;  // the whole plane faces away
                return 0.0;
            }
            const double dist2 = std::max(d.squaredNorm(), 1e-12), dist = std::sqrt(dist2);
            // The solid angle seen from afar (area × cos / d²), at most a hemisphere.
            const double omega = std::min(2.0 * M_PI, e.size * std::abs(height) / (dist2 * dist));
            const double cosine =
                oriented ? facing(at.n, -d / dist, std::min(1.0, e.radius / dist)) : 1.0;
            return e.luminance * omega * cosine;
        }
        case Kind::Point: {
            const Vec3 d = e.centre - at.p;
            const double dist2 = std::max(d.squaredNorm(), 1e-12);
            const double cosine = oriented ? facing(at.n, d / std::sqrt(dist2), 0.0) : 1.0;
            return e.luminance * cosine / dist2;
        }
        case Kind::Emissive:
            return e.luminance / std::max({(e.centre - at.p).squaredNorm(), e.size, 1e-12});
        case Kind::Environment:
            // A uniform sky's irradiance on a plane; a constant one counts a quarter of it, as BSDF
            // sampling finds light that comes from everywhere as well as light sampling does.
            return e.luminance * M_PI * (env_.is_constant() ? kConstantEnvironmentShare : 1.0);
    }
    return 0.0;
}

LightSet::ChoiceTotals LightSet::totals(const Receiver& at) const {
    ChoiceTotals t;
    for (const Entry& e : entries_) {
        bool reachable;
        t.sum += estimate(e, at, &reachable);
        t.reachable += reachable;
    }
    return t;
}

double LightSet::choice_pmf(const Entry& e, const Receiver& at, const ChoiceTotals& t) const {
    bool reachable;
    const double w = estimate(e, at, &reachable);
    return choice_pmf(w, reachable, t);
}

double LightSet::choice_pmf(double w, bool reachable, const ChoiceTotals& t) {
    if (!reachable) return 0.0;
    // All below the horizon by the estimate (only a glossy lobe past it can gather): uniform.
    if (!(t.sum > 0)) return 1.0 / t.reachable;
    return (1.0 - kUniformShare) * w / t.sum + kUniformShare / t.reachable;
}

double LightSet::choice_pmf(int entry, const Receiver& at) const {
    if (entry < 0) return 0.0;
    return choice_pmf(entries_[size_t(entry)], at, totals(at));
}

bool LightSet::sample(const Receiver& at, double u_choice, const Vec2& u, LightSample* s) const {
    const Vec3& p = at.p;
    // The estimates once, kept for the walk when there are few lights (always, in recipes).
    constexpr size_t kKept = 8;
    double kept[kKept];
    bool kept_reachable[kKept];
    ChoiceTotals totals_at_p;
    for (size_t i = 0; i < entries_.size(); ++i) {
        bool reachable;
        const double w = estimate(entries_[i], at, &reachable);
        if (i < kKept) kept[i] = w, kept_reachable[i] = reachable;
        totals_at_p.sum += w;
        totals_at_p.reachable += reachable;
    }
    if (totals_at_p.reachable == 0) return false;
    // Walk the entries' probabilities; rounding leaves u past the end at most to the last one
    // that can reach p.
    const Entry* chosen = nullptr;
    double pick = 0, cumulative = 0;
    for (size_t i = 0; i < entries_.size(); ++i) {
        const double pmf = i < kKept ? choice_pmf(kept[i], kept_reachable[i], totals_at_p)
                                     : choice_pmf(entries_[i], at, totals_at_p);
        if (!(pmf > 0)) continue;
        chosen = &entries_[i];
        pick = pmf;
        cumulative += pmf;
        if (u_choice < cumulative) break;
    }
    const Entry& e = *chosen;
    switch (e.kind) {
        case Kind::Rect: {
            const RectLight& r = scene_.rect_lights()[e.index];
            const Vec3 q = r.corner + u.x() * r.edge_u + u.y() * r.edge_v;
            Vec3 d = q - p;
            const double dist2 = d.squaredNorm();
            if (!(dist2 > 0)) return false;
            const double dist = std::sqrt(dist2);
            d /= dist;
            const double cos_l = -d.dot(e.normal);
            if (!(cos_l > 0) && !r.two_sided) return false;
            s->wi = d;
            s->distance = dist;
            s->radiance = r.radiance;
            s->pdf = pick * dist2 / (std::abs(cos_l) * e.size);
            s->delta = false;
            return s->pdf > 0 && std::isfinite(s->pdf);
        }
        case Kind::Point: {
            const PointLight& pl = points_[e.index];
            Vec3 d = pl.position - p;
            const double dist2 = d.squaredNorm();
            if (!(dist2 > 0)) return false;
            const double dist = std::sqrt(dist2);
            s->wi = d / dist;
            s->distance = dist;
            s->radiance = pl.intensity / float(dist2);
            s->pdf = pick;
            s->delta = true;
            return true;
        }
        case Kind::Emissive: {
            // u.x picks the triangle and, remapped, places the point: stratification survives.
            double tri_pick, a;
            const int k = emissive_choice_.sample_discrete(u.x(), &tri_pick, &a);
            const EmissiveTriangle& t = emissive_[k];
            const double b = u.y();
            // Uniform point on the triangle.
            const double su = std::sqrt(a);
            const double b1 = 1.0 - su, b2 = b * su;
            const Vec3 q = t.p0 + b1 * t.e1 + b2 * t.e2;
            Vec3 d = q - p;
            const double dist2 = d.squaredNorm();
            if (!(dist2 > 0)) return false;
            const double dist = std::sqrt(dist2);
            d /= dist;
            const double cos_l = std::abs(d.dot(t.unit_normal));
            if (!(cos_l > 0)) return false;
            s->wi = d;
            s->distance = dist;
            s->radiance = t.emission;
            s->pdf = pick * tri_pick * dist2 / (cos_l * t.area);
            s->delta = false;
            return std::isfinite(s->pdf) && s->pdf > 0;
        }
        case Kind::Environment: {
            double pdf;
            Rgb L;
            Vec3 d;
            if (!env_.sample(u, &d, &L, &pdf)) return false;
            s->wi = d;
            s->distance = std::numeric_limits<double>::infinity();
            s->radiance = L;
            s->pdf = pick * pdf;
            s->delta = false;
            return s->pdf > 0;
        }
    }
    return false;
}

double LightSet::pdf_rect(int rect, const Receiver& at, const Vec3& wi, double distance) const {
    const int entry = rect_entry_[size_t(rect)];
    if (entry < 0) return 0.0;  // a black rectangle: never chosen
    const Entry& e = entries_[size_t(entry)];
    const double cos_l = std::abs(wi.dot(e.normal));
    if (!(cos_l > 0)) return 0.0;
    return choice_pmf(entry, at) * distance * distance / (cos_l * e.size);
}

Rgb LightSet::rect_radiance(int rect, const Vec3& wi) const {
    const RectLight& r = scene_.rect_lights()[rect];
    if (!r.two_sided && wi.dot(r.normal()) >= 0) return Rgb::Zero();  // seen from the back
    return r.radiance;
}

double LightSet::pdf_environment(const Receiver& at, const Vec3& wi) const {
    if (env_entry_ < 0) return 0.0;
    return choice_pmf(env_entry_, at) * env_.pdf(wi);
}

double LightSet::pdf_emissive(int instance, int prim, const Receiver& at, const Vec3& wi,
                              double distance, const Vec3& n_light) const {
    if (emissive_entry_ < 0 || instance >= int(emissive_index_.size())) return 0.0;
    const auto& idx = emissive_index_[instance];
    if (prim < 0 || prim >= int(idx.size()) || idx[prim] < 0) return 0.0;
    const EmissiveTriangle& t = emissive_[idx[prim]];
    const double cos_l = std::abs(wi.dot(n_light));
    if (!(cos_l > 0)) return 0.0;
    return choice_pmf(emissive_entry_, at) * emissive_choice_.pmf(idx[prim]) * distance * distance /
           (cos_l * t.area);
}

}  // namespace ov9d
