#include "ov9d/render/shape_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "ov9d/core/error.h"
#include "ov9d/render/shadow_terminator.h"

namespace ov9d {
namespace {

const std::vector<Texture>& no_textures() {
    static const std::vector<Texture> none;
    return none;
}

}  // namespace

ShapeBvh::ShapeBvh(const EmbreeDevice& device, const Mesh& mesh) : mesh_(&mesh) {
    // Validate before Embree allocates anything: a constructor that throws runs no destructor.
    if (mesh.triangles.empty()) throw Error(mesh.source, "mesh has no triangles to render");
    bbox_min_ = Vec3::Constant(std::numeric_limits<double>::infinity());
    bbox_max_ = -bbox_min_;
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const Eigen::Vector3f& p = mesh.positions[i];
        if (!p.allFinite())
            throw Error(mesh.source, "vertex " + std::to_string(i) + " is not finite");
        bbox_min_ = bbox_min_.cwiseMin(p.cast<double>());
        bbox_max_ = bbox_max_.cwiseMax(p.cast<double>());
    }
    const int n = static_cast<int>(mesh.positions.size());
    for (size_t i = 0; i < mesh.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k)
            if (mesh.triangles[i][k] < 0 || mesh.triangles[i][k] >= n)
                throw Error(mesh.source, "triangle " + std::to_string(i) + " has vertex index " +
                                             std::to_string(mesh.triangles[i][k]) +
                                             " out of range");

    scene_ = rtcNewScene(device.get());
    // Embree runs a context filter inside the instanced scene, so that scene needs the flag.
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geom = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.positions.size()));
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    if (!vertices || !indices) {
        rtcReleaseGeometry(geom);
        rtcReleaseScene(scene_);
        scene_ = nullptr;
        device.check("cannot allocate the BVH of " + mesh.source);
        throw Error(mesh.source, "cannot allocate the BVH");
    }
    for (size_t i = 0; i < mesh.positions.size(); ++i)
        for (int c = 0; c < 3; ++c) vertices[3 * i + c] = mesh.positions[i][c];
    for (size_t i = 0; i < mesh.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k)
            indices[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(scene_, geom, 0);
    rtcReleaseGeometry(geom);
    finish(device);
}

ShapeBvh::ShapeBvh(const EmbreeDevice& device, double radius_mm, const Material& material)
    : radius_mm_(radius_mm), sphere_materials_{material} {
    if (!(radius_mm > 0) || !std::isfinite(radius_mm))
        throw Error("sphere", "radius must be a positive number");
    scene_ = rtcNewScene(device.get());
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    RTCGeometry geom = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* point = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
    point[0] = point[1] = point[2] = 0.0f;
    point[3] = static_cast<float>(radius_mm);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(scene_, geom, 0);
    rtcReleaseGeometry(geom);
    bbox_min_ = Vec3::Constant(-radius_mm);
    bbox_max_ = Vec3::Constant(radius_mm);
    finish(device);
}

void ShapeBvh::finish(const EmbreeDevice& device) {
    rtcCommitScene(scene_);
    try {
        device.check("cannot build a BVH");
    } catch (...) {
        rtcReleaseScene(scene_);
        scene_ = nullptr;
        throw;
    }
}

ShapeBvh::~ShapeBvh() {
    if (scene_) rtcReleaseScene(scene_);
}

const std::vector<Material>& ShapeBvh::materials() const {
    return mesh_ ? mesh_->materials : sphere_materials_;
}

const std::vector<Texture>& ShapeBvh::textures() const {
    return mesh_ ? mesh_->textures : no_textures();
}

namespace {

// Where a ray meets a triangle plane, in double precision.
struct TriangleHit {
    double b1, b2, t;
};

// Möller–Trumbore in double; nullopt where it puts the hit behind the origin or nowhere (the
// ray grazes the plane or starts on it). A near-parallel ray keeps Embree's answer.
std::optional<TriangleHit> refine_triangle(const Vec3& o, const Vec3& d, const Vec3& p0,
                                           const Vec3& e1, const Vec3& e2,
                                           const TriangleHit& embree) {
    const Vec3 pvec = d.cross(e2);
    const double det = e1.dot(pvec);
    if (!(std::abs(det) > 1e-300)) return embree;
    const double inv = 1.0 / det;
    const Vec3 tvec = o - p0;
    const Vec3 qvec = tvec.cross(e1);
    TriangleHit hit{tvec.dot(pvec) * inv, d.dot(qvec) * inv, e2.dot(qvec) * inv};
    if (!(hit.t > 0) || !std::isfinite(hit.t)) return std::nullopt;
    // Embree's watertight float test can accept an edge graze the double test rejects by a
    // hair; clamp onto the triangle then, keeping the plane's exact t.
    if (hit.b1 < 0 || hit.b2 < 0 || hit.b1 + hit.b2 > 1) {
        hit.b1 = std::clamp(hit.b1, 0.0, 1.0);
        hit.b2 = std::clamp(hit.b2, 0.0, 1.0 - hit.b1);
    }
    return hit;
}

// |o + t d|² = r²: the nearer root in front of the origin, in double precision; nullopt where
// the double test misses (a graze) or finds the sphere behind.
std::optional<double> refine_sphere(const Vec3& o, const Vec3& d, double radius) {
    const double a = d.squaredNorm(), b = o.dot(d), c = o.squaredNorm() - radius * radius;
    const double disc = b * b - a * c;
    if (!(disc >= 0)) return std::nullopt;
    const double sq = std::sqrt(disc);
    // Numerically stable roots: q = −(b + sign(b)·√disc).
    const double q = -(b + std::copysign(sq, b));
    double t0 = q / a, t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    const double t = t0 > 0 ? t0 : t1;
    if (!(t > 0)) return std::nullopt;
    return t;
}

}  // namespace

SurfaceHit ShapeBvh::refine_hit(const Vec3& o, const Vec3& d, int prim, float u, float v,
                                double t_hint) const {
    return mesh_ ? triangle_hit(o, d, prim, u, v, t_hint) : sphere_hit(o, d, t_hint);
}

SurfaceHit ShapeBvh::sphere_hit(const Vec3& o, const Vec3& d, double t_hint) const {
    SurfaceHit hit;
    hit.prim = 0;
    const std::optional<double> t = refine_sphere(o, d, radius_mm_);
    hit.refined = t.has_value();
    hit.t = t ? *t : t_hint;
    hit.p_model = o + hit.t * d;
    hit.p_shadow_model = hit.p_model;
    hit.ng_model = hit.p_model.normalized();
    hit.ns_model = hit.ng_model;
    // Spherical UVs, for completeness: u around z, v from the pole.
    const Vec3& n = hit.ng_model;
    hit.uv = Eigen::Vector2f(float(0.5 + std::atan2(n.y(), n.x()) / (2 * M_PI)),
                             float(std::acos(std::clamp(n.z(), -1.0, 1.0)) / M_PI));
    hit.dpdu_model = Vec3(-n.y(), n.x(), 0.0);
    hit.dpdv_model = n.cross(hit.dpdu_model);
    hit.material = 0;
    return hit;
}

SurfaceHit ShapeBvh::triangle_hit(const Vec3& o, const Vec3& d, int prim, float u, float v,
                                  double t_hint) const {
    const Eigen::Vector3i& tri = mesh_->triangles[prim];
    const Vec3 p0 = mesh_->positions[tri[0]].cast<double>();
    const Vec3 p1 = mesh_->positions[tri[1]].cast<double>();
    const Vec3 p2 = mesh_->positions[tri[2]].cast<double>();
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const TriangleHit embree{u, v, t_hint};
    const std::optional<TriangleHit> refined = refine_triangle(o, d, p0, e1, e2, embree);
    const TriangleHit& at = refined ? *refined : embree;
    SurfaceHit hit;
    hit.prim = prim;
    hit.refined = refined.has_value();
    hit.t = at.t;
    hit.p_model = o + at.t * d;
    const Vec3 ng = e1.cross(e2);
    const double ng_len = ng.norm();
    hit.ng_model = ng_len > 0 ? Vec3(ng / ng_len) : Vec3::UnitZ();
    hit.ns_model = hit.ng_model;
    hit.p_shadow_model = hit.p_model;
    const double b0 = 1.0 - at.b1 - at.b2, b1 = at.b1, b2 = at.b2;
    if (mesh_->has_normals()) {
        const Eigen::Vector3f* n = &mesh_->corner_normals[3 * size_t(prim)];
        const Vec3 normals[3] = {n[0].cast<double>(), n[1].cast<double>(), n[2].cast<double>()};
        const Vec3 ns = b0 * normals[0] + b1 * normals[1] + b2 * normals[2];
        if (ns.squaredNorm() > 1e-24 && ns.allFinite()) {
            hit.ns_model = ns.normalized();
            const Vec3 corners[3] = {p0, p1, p2};
            const double b[3] = {b0, b1, b2};
            const Vec3 ng_front = hit.ng_model.dot(d) > 0 ? Vec3(-hit.ng_model) : hit.ng_model;
            const Vec3 lifted =
                shadow_origin_on_smooth_surface(hit.p_model, corners, normals, b, ng_front);
            if (lifted.allFinite()) hit.p_shadow_model = lifted;
        }
    }
    if (mesh_->has_uvs()) {
        const Eigen::Vector2f* uv = &mesh_->corner_uvs[3 * size_t(prim)];
        hit.uv = float(b0) * uv[0] + float(b1) * uv[1] + float(b2) * uv[2];
        // dp/du from the UV parametrisation of the triangle, for tangent-space normal maps.
        const Eigen::Vector2d duv1 = (uv[1] - uv[0]).cast<double>();
        const Eigen::Vector2d duv2 = (uv[2] - uv[0]).cast<double>();
        const double uv_det = duv1.x() * duv2.y() - duv1.y() * duv2.x();
        if (std::abs(uv_det) > 1e-20) {
            hit.dpdu_model = (duv2.y() * e1 - duv1.y() * e2) / uv_det;
            hit.dpdv_model = (duv1.x() * e2 - duv2.x() * e1) / uv_det;
        }
    }
    hit.material = mesh_->triangle_materials.empty() ? 0 : mesh_->triangle_materials[prim];
    if (hit.material < 0 || hit.material >= int(mesh_->materials.size())) hit.material = 0;
    return hit;
}

}  // namespace ov9d
