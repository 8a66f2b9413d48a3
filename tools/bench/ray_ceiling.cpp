#include "ray_ceiling.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ov9d/render/embree_ray.h"

namespace ov9d::bench {
namespace {

struct PixelRays {
    float cx, cy, inv_fx, inv_fy;
    float dir_x(int x) const { return (x + 0.5f - cx) * inv_fx; }
    float dir_y(int y) const { return (y + 0.5f - cy) * inv_fy; }
};

RTCIntersectContext coherent_context() {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return ctx;
}

void trace_rows_single(RTCScene scene, const Camera& cam, const PixelRays& pr, unsigned mask,
                       const PixelBox& box, std::vector<float>& t) {
    const int W = cam.width;
    tbb::parallel_for(box.y0, box.y1, [&](int y) {
        RTCIntersectContext ctx = coherent_context();
        const float dy = pr.dir_y(y);
        for (int x = box.x0; x < box.x1; ++x) {
            RTCRayHit rh =
                ray_hit_query(Eigen::Vector3f::Zero(), Eigen::Vector3f(pr.dir_x(x), dy, 1.0f),
                              std::numeric_limits<float>::infinity(), mask);
            rtcIntersect1(scene, &ctx, &rh);
            t[size_t(y) * W + x] = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? rh.ray.tfar : 0.0f;
        }
    });
}

// One packet type per width: Embree's RTCRayHitN structs are fixed-size SoA layouts.
template <int N>
struct Packet;
template <>
struct Packet<8> {
    using Type = RTCRayHit8;
    static constexpr int kBlockW = 4, kBlockH = 2;
    static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, Type* r) {
        rtcIntersect8(valid, s, c, r);
    }
};
template <>
struct Packet<16> {
    using Type = RTCRayHit16;
    static constexpr int kBlockW = 4, kBlockH = 4;
    static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, Type* r) {
        rtcIntersect16(valid, s, c, r);
    }
};

template <int N>
void trace_blocks(RTCScene scene, const Camera& cam, const PixelRays& pr, unsigned mask,
                  const PixelBox& box, std::vector<float>& t) {
    using P = Packet<N>;
    const int W = box.x1, H = box.y1, W_image = cam.width;
    const int block_rows = (box.y1 - box.y0 + P::kBlockH - 1) / P::kBlockH;
    tbb::parallel_for(0, block_rows, [&](int by) {
        RTCIntersectContext ctx = coherent_context();
        const int y0 = box.y0 + by * P::kBlockH;
        for (int x0 = box.x0; x0 < box.x1; x0 += P::kBlockW) {
            alignas(64) int valid[N];
            alignas(64) typename P::Type rh;
            for (int i = 0; i < N; ++i) {
                const int x = x0 + i % P::kBlockW, y = y0 + i / P::kBlockW;
                valid[i] = (x < W && y < H) ? -1 : 0;
                set_ray_lane(rh, i, Eigen::Vector3f::Zero(),
                             Eigen::Vector3f(pr.dir_x(x), pr.dir_y(y), 1.0f),
                             std::numeric_limits<float>::infinity(), mask);
            }
            P::intersect(valid, scene, &ctx, &rh);
            for (int i = 0; i < N; ++i) {
                if (!valid[i]) continue;
                const int x = x0 + i % P::kBlockW, y = y0 + i / P::kBlockW;
                t[size_t(y) * W_image + x] =
                    rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID ? rh.ray.tfar[i] : 0.0f;
            }
        }
    });
}

}  // namespace

void trace_pixel_centres(RTCScene scene, const Camera& camera, unsigned mask, PacketWidth width,
                         const PixelBox& box, std::vector<float>* t) {
    const size_t n = size_t(camera.width) * camera.height;
    if (box.area() < long(n))
        t->assign(n, 0.0f);  // the skipped pixels are misses
    else
        t->resize(n);
    const PixelRays pr{float(camera.cx()), float(camera.cy()), float(1.0 / camera.fx()),
                       float(1.0 / camera.fy())};
    switch (width) {
        case PacketWidth::One:
            trace_rows_single(scene, camera, pr, mask, box, *t);
            break;
        case PacketWidth::Eight:
            trace_blocks<8>(scene, camera, pr, mask, box, *t);
            break;
        case PacketWidth::Sixteen:
            trace_blocks<16>(scene, camera, pr, mask, box, *t);
            break;
    }
}

PixelBox projected_box(const Vec3& lo, const Vec3& hi, const RigidTransform& cam_from_model,
                       const Camera& cam, bool canvas) {
    const int W = cam.width, H = cam.height;
    const PixelBox clip = canvas ? PixelBox{-W, -H, 2 * W, 2 * H} : PixelBox::image(cam);
    double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
    for (int c = 0; c < 8; ++c) {
        const Vec3 p = cam_from_model * Vec3((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                             (c & 4) ? hi.z() : lo.z());
        if (p.z() <= 1e-6) return clip;
        const Vec2 uv = cam.project(p);
        u0 = std::min(u0, uv.x());
        u1 = std::max(u1, uv.x());
        v0 = std::min(v0, uv.y());
        v1 = std::max(v1, uv.y());
    }
    auto clamp = [](double v, int lo_, int hi_) {
        return int(std::clamp(v, double(lo_), double(hi_)));
    };
    return {clamp(std::floor(u0) - 1, clip.x0, clip.x1),
            clamp(std::floor(v0) - 1, clip.y0, clip.y1), clamp(std::ceil(u1) + 1, clip.x0, clip.x1),
            clamp(std::ceil(v1) + 1, clip.y0, clip.y1)};
}

}  // namespace ov9d::bench
