#include "ov9d/render/gt_passes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ov9d/core/error.h"
#include "ov9d/render/coverage.h"
#include "ov9d/render/embree_ray.h"

namespace ov9d {
namespace {

// For amodal queries when several objects share a mask bit (> 30 objects): only hits on the
// wanted instance count.
struct InstanceFilterContext {
    RTCIntersectContext context;
    unsigned wanted_instance;
};

void instance_filter(const RTCFilterFunctionNArguments* args) {
    const auto* ctx = reinterpret_cast<const InstanceFilterContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        unsigned inst = RTCHitN_instID(args->hit, args->N, i, 0);
        if (inst != ctx->wanted_instance) args->valid[i] = 0;
    }
}

// Pixel bounds [x0, x1) × [y0, y1) on the canvas [−W, 2W) × [−H, 2H) that can contain the
// projection of the instance's bounding box; the whole canvas if the box reaches behind the
// camera.
std::array<int, 4> projected_bounds(const RenderInstance& inst, const Camera& cam) {
    const int W = cam.width, H = cam.height;
    std::array<int, 4> all{-W, -H, 2 * W, 2 * H};
    const Vec3 lo = inst.shape->bbox_min(), hi = inst.shape->bbox_max();
    double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
    for (int c = 0; c < 8; ++c) {
        Vec3 corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                    (c & 4) ? hi.z() : lo.z());
        Vec3 p = inst.cam_from_model * corner;
        if (p.z() <= 1e-6) return all;
        Vec2 uv = cam.project(p);
        u0 = std::min(u0, uv.x());
        u1 = std::max(u1, uv.x());
        v0 = std::min(v0, uv.y());
        v1 = std::max(v1, uv.y());
    }
    // Pixel x samples at x + 0.5: include every pixel whose centre may fall inside, plus one.
    auto clampi = [](double v, int lo_, int hi_) {
        return static_cast<int>(std::clamp(v, double(lo_), double(hi_)));
    };
    return {clampi(std::floor(u0) - 1, -W, 2 * W), clampi(std::floor(v0) - 1, -H, 2 * H),
            clampi(std::ceil(u1) + 1, -W, 2 * W), clampi(std::ceil(v1) + 1, -H, 2 * H)};
}

// bop_toolkit's calc_2d_bbox: [min x, min y, max x − min x, max y − min y].
struct BoxAccumulator {
    int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = std::numeric_limits<int>::min(),
        y1 = x1;
    void add(int x, int y) {
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
    }
    void merge(const BoxAccumulator& o) {
        x0 = std::min(x0, o.x0);
        y0 = std::min(y0, o.y0);
        x1 = std::max(x1, o.x1);
        y1 = std::max(y1, o.y1);
    }
    std::array<int, 4> box() const { return {x0, y0, x1 - x0, y1 - y0}; }
};

// Pass 1, one pixel: the visible surface Embree found along the ray through the pixel centre
// (camera-frame direction `dir`, z = 1), refined in double precision where that holds.
void record_visible(const FrameScene& scene, int x, int y, const Vec3& dir, unsigned inst_id,
                    unsigned prim, float u, float v, float tfar, GtImages* gt) {
    const RenderInstance& inst = scene.instances()[inst_id];
    const RigidTransform model_from_cam = inst.cam_from_model.inverse();
    // The ray from the camera centre, in the model frame.
    const SurfaceHit hit =
        inst.shape->refine_hit(model_from_cam.t, model_from_cam.R * dir, int(prim), u, v, tfar);
    const size_t p = gt->pixel(x, y);
    gt->depth_mm[p] = static_cast<float>(hit.t * dir.z());  // dir.z = 1: t is z
    Vec3 n_cam = inst.cam_from_model.R * hit.ng_model;
    if (n_cam.dot(dir) > 0) n_cam = -n_cam;
    gt->normal_cam[p] = n_cam.cast<float>();
    const int g = scene.gt_index(int(inst_id));
    if (g < 0) return;
    gt->gt_index[p] = g;
    const Vec3 size = inst.shape->bbox_max() - inst.shape->bbox_min();
    gt->nocs[p] = nocs_of(hit.p_model, size.norm());
    gt->objects[g].visible[p] = 1;
    gt->objects[g].amodal[p] = 1;
}

// Pass 1, one 4×4 block of pixels with corner (x0, y0): a 16-ray packet, only for the pixels a
// projected bounding box covers.
void trace_visible_block(const FrameScene& scene, const Camera& camera,
                         const std::vector<std::uint8_t>& covered, int x0, int y0,
                         RTCIntersectContext* ctx, GtImages* gt) {
    const int W = camera.width, H = camera.height;
    alignas(64) int valid[16];
    bool any = false;
    for (int i = 0; i < 16; ++i) {
        const int x = x0 + (i & 3), y = y0 + (i >> 2);
        valid[i] = (x < W && y < H && covered[size_t(y) * W + x]) ? -1 : 0;
        any |= valid[i] != 0;
    }
    if (!any) return;  // most blocks: decided before building any ray
    RTCRayHit16 rh;
    for (int i = 0; i < 16; ++i) {
        const int x = x0 + (i & 3), y = y0 + (i >> 2);
        const Vec3 dir = camera_ray_dir(camera, x + 0.5, y + 0.5);
        set_ray_lane(rh, i, Eigen::Vector3f::Zero(), dir.cast<float>(),
                     std::numeric_limits<float>::infinity(), kSolidMask);
    }
    rtcIntersect16(valid, scene.scene(), ctx, &rh);
    for (int i = 0; i < 16; ++i) {
        if (!valid[i] || rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
        const int x = x0 + (i & 3), y = y0 + (i >> 2);
        record_visible(scene, x, y, camera_ray_dir(camera, x + 0.5, y + 0.5), rh.hit.instID[0][i],
                       rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i], rh.ray.tfar[i], gt);
    }
}

// Pass 1: the visible surface of each pixel centre, in 4×4 packets (camera rays are coherent),
// only where a projected bounding box can be met: elsewhere nothing is hit. Bands of four rows
// run in parallel; each pixel is written by one band only.
void visible_surface_pass(const FrameScene& scene, const Camera& camera, GtImages* gt) {
    const std::vector<std::uint8_t> covered = projected_coverage(scene, camera, false);
    tbb::parallel_for(0, (camera.height + 3) / 4, [&](int band) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        for (int x0 = 0; x0 < camera.width; x0 += 4)
            trace_visible_block(scene, camera, covered, x0, 4 * band, &ctx, gt);
    });
}

// What one row of pass 2 found: canvas pixels covered, and their box.
struct AmodalRow {
    int all = 0;
    BoxAccumulator box;
};

// Pass 2, one canvas row y of object g over columns [x0, x1): a pixel is the object's if pass 1
// saw it there, or else if a ray that can hit only this object is occluded.
AmodalRow amodal_row(const FrameScene& scene, const Camera& camera, int g, int y, int x0, int x1,
                     ObjectGt* obj) {
    const int W = camera.width, H = camera.height;
    const int inst_index = scene.object_instances()[g];
    InstanceFilterContext fctx;
    rtcInitIntersectContext(&fctx.context);
    fctx.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    fctx.wanted_instance = static_cast<unsigned>(inst_index);
    if (scene.object_count() > 30) fctx.context.filter = instance_filter;  // shared mask bits
    AmodalRow row;
    for (int x = x0; x < x1; ++x) {
        const bool inside = x >= 0 && y >= 0 && x < W && y < H;
        const size_t p = inside ? size_t(y) * W + x : 0;
        bool covered = inside && obj->visible[p];
        if (!covered) {
            RTCRay ray;
            set_ray(ray, Eigen::Vector3f::Zero(),
                    camera_ray_dir(camera, x + 0.5, y + 0.5).cast<float>(),
                    std::numeric_limits<float>::infinity(), object_mask_bit(g));
            rtcOccluded1(scene.scene(), &fctx.context, &ray);
            covered = ray.tfar < 0;  // Embree marks an occluded ray with tfar = −inf
        }
        if (!covered) continue;
        ++row.all;
        row.box.add(x, y);
        if (inside) obj->amodal[p] = 1;
    }
    return row;
}

// bop_toolkit's counts and boxes of object g, from its amodal rows and the finished masks.
void count_object(const std::vector<AmodalRow>& rows, const GtImages& gt, ObjectGt* obj) {
    BoxAccumulator box;
    for (const AmodalRow& row : rows) {
        obj->px_count_all += row.all;
        box.merge(row.box);
    }
    BoxAccumulator box_visib;
    for (int y = 0; y < gt.height; ++y)
        for (int x = 0; x < gt.width; ++x) {
            const size_t p = gt.pixel(x, y);
            if (obj->visible[p]) {
                ++obj->px_count_visib;
                box_visib.add(x, y);
            }
            if (obj->amodal[p] && gt.depth_mm[p] > 0) ++obj->px_count_valid;
        }
    // As bop_toolkit: boxes only for objects with a visible pixel.
    if (obj->px_count_visib > 0) {
        obj->bbox_obj = box.box();
        obj->bbox_visib = box_visib.box();
    }
    obj->visib_fract =
        obj->px_count_all > 0 ? double(obj->px_count_visib) / obj->px_count_all : 0.0;
}

// Pass 2: per object, the pixels of the 3W×3H canvas inside its projected box that pass 1 did
// not already give it, with rays that can hit only that object (its mask bit, and the instance
// filter when bits are shared). Rows run in parallel; their counts are summed in row order.
void amodal_pass(const FrameScene& scene, const Camera& camera, int g, GtImages* gt) {
    const RenderInstance& inst = scene.instances()[scene.object_instances()[g]];
    const auto b = projected_bounds(inst, camera);
    ObjectGt& obj = gt->objects[g];
    std::vector<AmodalRow> rows(std::max(0, b[3] - b[1]));
    tbb::parallel_for(b[1], b[3], [&](int y) {
        rows[y - b[1]] = amodal_row(scene, camera, g, y, b[0], b[2], &obj);
    });
    count_object(rows, *gt, &obj);
}

GtImages empty_gt(int width, int height, int objects) {
    GtImages gt;
    gt.width = width;
    gt.height = height;
    const size_t n = size_t(width) * height;
    gt.depth_mm.assign(n, 0.0f);
    gt.gt_index.assign(n, -1);
    gt.nocs.assign(n, Eigen::Vector3f::Zero());
    gt.normal_cam.assign(n, Eigen::Vector3f::Zero());
    gt.objects.resize(objects);
    for (ObjectGt& o : gt.objects) {
        o.amodal.assign(n, 0);
        o.visible.assign(n, 0);
    }
    return gt;
}

}  // namespace

GtImages render_gt(const FrameScene& scene, const Camera& camera) {
    if (camera.width <= 0 || camera.height <= 0)
        throw Error("camera", "image size must be positive");
    if (!(camera.fx() > 0) || !(camera.fy() > 0) || !camera.K.allFinite())
        throw Error("camera", "focal lengths must be positive and finite");
    GtImages gt = empty_gt(camera.width, camera.height, scene.object_count());
    visible_surface_pass(scene, camera, &gt);
    for (int g = 0; g < scene.object_count(); ++g) amodal_pass(scene, camera, g, &gt);
    return gt;
}

}  // namespace ov9d
