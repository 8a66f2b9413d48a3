#include "ov9d/render/lights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ov9d/core/error.h"

namespace ov9d {

LightSet::LightSet(const FrameScene& scene, std::vector<PointLight> points, const Environment& env)
    : scene_(scene), points_(std::move(points)), env_(env) {
    std::vector<double> power;
    const auto& rects = scene.rect_lights();
    for (size_t i = 0; i < rects.size(); ++i) {
        const RectLight& r = rects[i];
        if (!r.radiance.allFinite() || r.radiance.minCoeff() < 0)
            throw Error("render", "rectangle light " + std::to_string(i) +
                                      " has a negative or non-finite radiance");
        entries_.push_back({Kind::Rect, int(i)});
        power.push_back(luminance(r.radiance) * r.area() * M_PI * (r.two_sided ? 2 : 1));
    }
    for (size_t i = 0; i < points_.size(); ++i) {
        const PointLight& pl = points_[i];
        if (!pl.intensity.allFinite() || pl.intensity.minCoeff() < 0 || !pl.position.allFinite())
            throw Error("render", "point light " + std::to_string(i) + " is not finite");
        entries_.push_back({Kind::Point, int(i)});
        power.push_back(4.0 * M_PI * luminance(pl.intensity));
    }

    // Emissive triangles of every instance.
    emissive_index_.resize(scene.instances().size());
    std::vector<double> tri_power;
    double scene_radius = 1.0;
    for (size_t i = 0; i < scene.instances().size(); ++i) {
        const RenderInstance& inst = scene.instances()[i];
        const Vec3 centre =
            inst.cam_from_model * (0.5 * (inst.shape->bbox_min() + inst.shape->bbox_max()));
        scene_radius = std::max(
            scene_radius,
            centre.norm() + 0.5 * (inst.shape->bbox_max() - inst.shape->bbox_min()).norm());
        const Mesh* mesh = inst.shape->mesh();
        if (!mesh) continue;
        bool any = false;
        for (const Material& m : mesh->materials) any |= m.emission.maxCoeff() > 0;
        if (!any) continue;
        emissive_index_[i].assign(mesh->triangles.size(), -1);
        for (size_t t = 0; t < mesh->triangles.size(); ++t) {
            int mi = mesh->triangle_materials.empty() ? 0 : mesh->triangle_materials[t];
            if (mi < 0 || mi >= int(mesh->materials.size())) continue;
            const Rgb e = mesh->materials[mi].emission;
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
            if (!(et.area > 0)) continue;
            emissive_index_[i][t] = int(emissive_.size());
            emissive_.push_back(et);
            tri_power.push_back(luminance(e) * et.area * M_PI);
        }
    }
    if (!emissive_.empty()) {
        emissive_choice_ = Distribution1D(tri_power);
        emissive_entry_ = int(entries_.size());
        entries_.push_back({Kind::Emissive, 0});
        power.push_back(emissive_choice_.total());
    }
    if (!env.is_black()) {
        env_entry_ = int(entries_.size());
        entries_.push_back({Kind::Environment, 0});
        // What the environment delivers onto the scene's bounding sphere.
        power.push_back(env.mean_luminance() * 4.0 * M_PI * M_PI * scene_radius * scene_radius);
    }
    choice_ = Distribution1D(power);
    rect_pick_.assign(rects.size(), 0.0);
    for (size_t e = 0; e < entries_.size(); ++e)
        if (entries_[e].kind == Kind::Rect) rect_pick_[entries_[e].index] = choice_.pmf(int(e));
}

bool LightSet::sample(const Vec3& p, double u_choice, const Vec2& u, LightSample* s) const {
    if (empty()) return false;
    double pick;
    const Entry& e = entries_[choice_.sample_discrete(u_choice, &pick)];
    if (!(pick > 0)) return false;
    switch (e.kind) {
        case Kind::Rect: {
            const RectLight& r = scene_.rect_lights()[e.index];
            const Vec3 q = r.corner + u.x() * r.edge_u + u.y() * r.edge_v;
            Vec3 d = q - p;
            const double dist2 = d.squaredNorm();
            if (!(dist2 > 0)) return false;
            const double dist = std::sqrt(dist2);
            d /= dist;
            const double cos_l = -d.dot(r.normal());
            if (!(cos_l > 0) && !r.two_sided) return false;
            s->wi = d;
            s->distance = dist;
            s->radiance = r.radiance;
            s->pdf = pick * dist2 / (std::abs(cos_l) * r.area());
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
            const Vec3 n = t.e1.cross(t.e2).normalized();
            const double cos_l = std::abs(d.dot(n));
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

double LightSet::pdf_rect(int rect, const Vec3& p, const Vec3& wi, double distance) const {
    const RectLight& r = scene_.rect_lights()[rect];
    const double cos_l = std::abs(wi.dot(r.normal()));
    if (!(cos_l > 0)) return 0.0;
    return rect_pick_[rect] * distance * distance / (cos_l * r.area());
}

Rgb LightSet::rect_radiance(int rect, const Vec3& wi) const {
    const RectLight& r = scene_.rect_lights()[rect];
    if (!r.two_sided && wi.dot(r.normal()) >= 0) return Rgb::Zero();  // seen from the back
    return r.radiance;
}

double LightSet::pdf_environment(const Vec3& wi) const {
    if (env_entry_ < 0) return 0.0;
    return choice_.pmf(env_entry_) * env_.pdf(wi);
}

double LightSet::pdf_emissive(int instance, int prim, const Vec3& p, const Vec3& wi,
                              double distance, const Vec3& n_light) const {
    if (emissive_entry_ < 0 || instance >= int(emissive_index_.size())) return 0.0;
    const auto& idx = emissive_index_[instance];
    if (prim < 0 || prim >= int(idx.size()) || idx[prim] < 0) return 0.0;
    const EmissiveTriangle& t = emissive_[idx[prim]];
    const double cos_l = std::abs(wi.dot(n_light));
    if (!(cos_l > 0)) return 0.0;
    return choice_.pmf(emissive_entry_) * emissive_choice_.pmf(idx[prim]) * distance * distance /
           (cos_l * t.area);
}

}  // namespace ov9d
