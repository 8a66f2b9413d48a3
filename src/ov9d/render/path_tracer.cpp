#include "ov9d/render/path_tracer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/render/adaptive_sampling.h"
#include "ov9d/render/bsdf.h"
#include "ov9d/render/coverage.h"
#include "ov9d/render/embree_ray.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/sampler.h"
#include "ov9d/render/shading.h"
#include "ov9d/render/shadow_terminator.h"

namespace ov9d {
namespace {

constexpr int kTile = 16;

double power_heuristic(double a, double b) {
    const double a2 = a * a, b2 = b * b;
    return a2 + b2 > 0 ? a2 / (a2 + b2) : 0.0;
}

// Moves a ray origin off the surface, to the side `dir` leaves towards: far enough that the float
// traversal cannot re-hit the surface, small against any object in mm.
Vec3 offset_origin(const Vec3& p, const Vec3& ng, const Vec3& dir) {
    const double eps = 1e-5 * (p.cwiseAbs().maxCoeff() + 1.0);
    return p + (ng.dot(dir) >= 0 ? eps : -eps) * ng;
}

// What a path carries from one vertex to the next.
struct PathState {
    Vec3 org = Vec3::Zero();  // camera frame, mm
    Vec3 dir;                 // unit
    Rgb beta = Rgb::Ones();   // throughput
    double prev_pdf = 0.0;    // solid-angle pdf of the BSDF sample that led here; 0 at the camera
    Vec3 prev_p = Vec3::Zero();
    Vec3 prev_n = Vec3::Zero();  // the shading normal there, on the viewer's side
};

class PathTracer {
  public:
    PathTracer(const FrameScene& scene, const Camera& cam, const LightSet& lights,
               const Environment& env, const Background& bg, const RenderSettings& settings)
        : scene_(scene), cam_(cam), lights_(lights), env_(env), bg_(bg), settings_(settings) {}

    Rgb background(const Vec3& dir, int x, int y) const {
        switch (bg_.kind) {
            case Background::Kind::Constant:
                return bg_.color;
            case Background::Kind::Image:
                return (*bg_.image)[size_t(y) * cam_.width + x];
            case Background::Kind::Environment:
            default:
                return env_.radiance(dir);
        }
    }

    int width() const { return cam_.width; }

    Rgb trace_background(int x, int y, PixelSampler& sampler) const {
        // next_2d is next_4d's first pair: the same position a traced sample would take, without
        // the light sample it will never need.
        return background(camera_dir(x, y, sampler.next_2d()), x, y);
    }

    // One sample of the radiance arriving through pixel (x, y).
    Rgb trace(int x, int y, PixelSampler& sampler) const {
        PathState path;
        // The camera ray's position in the pixel and the first light sample's position on the
        // light from one 4D point: jointly stratified, so a pixel whose texture varies across it
        // does not lose the light samples' stratification to their random pairing with it.
        const Eigen::Vector4d u0 = sampler.next_4d();
        path.dir = camera_dir(x, y, Vec2(u0[0], u0[1]));
        Vec2 u_first_light(u0[2], u0[3]);
        Rgb L = Rgb::Zero();
        for (int depth = 0;; ++depth) {
            RTCRayHit rh = intersect(path, depth);
            // A rectangle light is seen but not solid: shadow rays pass it (as Cycles' lamps),
            // so the path adds what it sends and looks on past it.
            while (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID &&
                   rh.hit.instID[0] == RTC_INVALID_GEOMETRY_ID) {
                L += rect_light_seen(path, depth, rh);
                // Strictly beyond it, even a hit at t = 0 (a ray starting on the light).
                rh = intersect(
                    path, depth,
                    std::max(rh.ray.tfar * (1.0f + 1e-5f), std::nextafter(rh.ray.tfar, HUGE_VALF)));
            }
            if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
                L += escaped(path, depth, x, y);
                break;
            }
            const int inst_id = int(rh.hit.instID[0]);
            const RenderInstance& inst = scene_.instances()[inst_id];
            const RigidTransform model_from_cam = inst.cam_from_model.inverse();
            // A graze that double precision rejects continues the path on Embree's hit, as the
            // GT pass sees the surface there too.
            const SurfaceHit hit =
                inst.shape->refine_hit(model_from_cam * path.org, model_from_cam.R * path.dir,
                                       int(rh.hit.primID), rh.hit.u, rh.hit.v, rh.ray.tfar);
            const ShadingPoint sp = shade(*inst.shape, hit, inst.cam_from_model, inst.materials);
            if (sp.emission.maxCoeff() > 0) L += emission_seen(path, depth, inst_id, hit, sp);
            if (depth + 1 >= settings_.max_depth) break;

            const Bsdf bsdf(sp.bsdf, sp.ns, sp.ng, -path.dir);
            const Vec2* u_light = depth == 0 ? &u_first_light : nullptr;
            if (light_sampling_alone(bsdf, depth)) {
                L += clamped(sample_ld(sp, bsdf, path.beta, sampler, u_light, false), depth);
                break;
            }
            L += clamped(sample_ld(sp, bsdf, path.beta, sampler, u_light), depth);
            if (!sample_next_vertex(bsdf, sp, depth, sampler, &path)) break;
        }
        return L;
    }

  private:
    Vec3 camera_dir(int x, int y, const Vec2& u) const {
        const Vec2 offset = settings_.filter.sample(u);
        return camera_ray_dir(cam_, x + offset.x(), y + offset.y()).normalized();
    }

    // At the path's last vertex that gathers light, its BSDF sample could only find a light
    // that light sampling finds too: the vertex after adds nothing but emission. For a Lambert
    // surface under lamps that each fill a modest solid angle (the recipes' panels and points;
    // no sky), MIS gives that sample little weight, so the vertex takes its light sample at full
    // weight instead, still unbiased, and the path ends there without the last ray and its
    // shading. A glossy lobe or a sky keeps both strategies: there BSDF sampling is the better
    // of the two; so does an emitter light sampling cannot pick.
    bool light_sampling_alone(const Bsdf& bsdf, int depth) const {
        return depth + 2 >= settings_.max_depth && !bsdf.has_specular_lobe() &&
               !lights_.has_environment() && lights_.samples_every_emitter();
    }

    // The closest surface along the path's next segment beyond `tnear`. Camera rays see rect
    // lights only if asked (Cycles' lamps are invisible to them).
    RTCRayHit intersect(const PathState& path, int depth, float tnear = 0.0f) const {
        const bool lights_seen = depth > 0 || settings_.lights_visible_to_camera;
        RTCRayHit rh = ray_hit_query(path.org.cast<float>(), path.dir.cast<float>(),
                                     std::numeric_limits<float>::infinity(),
                                     lights_seen ? kSolidMask | kLightMask : kSolidMask);
        rh.ray.tnear = tnear;
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        rtcIntersect1(scene_.scene(), &ctx, &rh);
        return rh;
    }

    // MIS weight of light that BSDF sampling found; the camera ray had no light sampling to
    // compete with (prev_pdf 0), and takes it all.
    static double bsdf_sampled_weight(const PathState& path, double light_pdf) {
        return path.prev_pdf > 0 ? power_heuristic(path.prev_pdf, light_pdf) : 1.0;
    }

    // A path that left the scene: the background for camera rays, the environment after.
    Rgb escaped(const PathState& path, int depth, int x, int y) const {
        if (depth == 0) return background(path.dir, x, y);
        const double w = bsdf_sampled_weight(
            path, lights_.pdf_environment({path.prev_p, path.prev_n}, path.dir));
        return clamped(path.beta.cwiseProduct(env_.radiance(path.dir)) * float(w), depth - 1);
    }

    Rgb rect_light_seen(const PathState& path, int depth, const RTCRayHit& rh) const {
        const int rect = int(rh.hit.geomID - scene_.first_light_geom());
        const Rgb Le = lights_.rect_radiance(rect, path.dir);
        const double w = bsdf_sampled_weight(
            path, lights_.pdf_rect(rect, {path.prev_p, path.prev_n}, path.dir, rh.ray.tfar));
        return clamped(path.beta.cwiseProduct(Le) * float(w), depth - 1);
    }

    Rgb emission_seen(const PathState& path, int depth, int inst_id, const SurfaceHit& hit,
                      const ShadingPoint& sp) const {
        const double w = bsdf_sampled_weight(
            path, lights_.pdf_emissive(inst_id, hit.prim, {path.prev_p, path.prev_n}, path.dir,
                                       hit.t, sp.ng));
        return clamped(path.beta.cwiseProduct(sp.emission) * float(w), depth - 1);
    }

    // Next-event estimation: one light sample, its shadow ray, weighted against BSDF sampling by
    // the power heuristic (at full weight if `against_bsdf` is false: no BSDF sample competes).
    // Returns beta · f · Le · w / pdf, in that order of products. Draws one sampler dimension
    // for the light's choice and, unless `u_position` gives the position on the light (the first
    // vertex's, from the camera's 4D point), one 2D pair: the same whatever happens.
    Rgb sample_ld(const ShadingPoint& sp, const Bsdf& bsdf, const Rgb& beta, PixelSampler& sampler,
                  const Vec2* u_position, bool against_bsdf = true) const {
        const double u_light = sampler.next_1d();
        const Vec2 u_light2 = u_position ? *u_position : sampler.next_2d();
        LightSample ls;
        if (!lights_.sample({sp.p, bsdf.normal()}, u_light, u_light2, &ls)) return Rgb::Zero();
        const Rgb f = bsdf.eval(ls.wi);
        if (!(f.maxCoeff() > 0 && ls.radiance.maxCoeff() > 0)) return Rgb::Zero();
        if (!unoccluded(sp, ls)) return Rgb::Zero();
        const double w = ls.delta || !against_bsdf ? 1.0 : power_heuristic(ls.pdf, bsdf.pdf(ls.wi));
        return beta.cwiseProduct(f).cwiseProduct(ls.radiance) * float(w / ls.pdf);
    }

    // Whether the light sample is visible from the shading point. The shadow ray starts on the
    // smooth surface (sp.p_shadow, shadow_ray_start: no self-shadowed terminator on coarse
    // meshes) and aims at the sampled point of the light; it stops short of the light's own
    // surface (an emissive mesh is solid).
    bool unoccluded(const ShadingPoint& sp, const LightSample& ls) const {
        const bool finite = std::isfinite(ls.distance);
        const Vec3 target = finite ? Vec3(sp.p + ls.distance * ls.wi) : Vec3::Zero();
        const Vec3 dir = finite ? Vec3((target - sp.p_shadow).normalized()) : ls.wi;
        const Vec3 o = offset_origin(shadow_ray_start(sp.p, sp.p_shadow, sp.ng, dir), sp.ng, dir);
        float tfar = std::numeric_limits<float>::infinity();
        if (finite) {
            const double length = (target - o).norm();
            if (!(length > 0) || !dir.allFinite()) return true;
            tfar = float(length * (1.0 - 1e-4));
        }
        RTCRay shadow;
        set_ray(shadow, o.cast<float>(), dir.cast<float>(), tfar, kSolidMask);
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        rtcOccluded1(scene_.scene(), &ctx, &shadow);
        return shadow.tfar >= 0;  // Embree marks an occluded ray with tfar = −inf
    }

    // Samples the BSDF for the path's next direction and applies Russian roulette; false ends
    // the path. Draws three sampler dimensions whatever happens.
    bool sample_next_vertex(const Bsdf& bsdf, const ShadingPoint& sp, int depth,
                            PixelSampler& sampler, PathState* path) const {
        const double u_lobe = sampler.next_1d();
        const Vec2 u_dir = sampler.next_2d();
        const double u_rr = sampler.next_1d();
        BsdfSample bs;
        if (!bsdf.sample(u_lobe, u_dir, &bs)) return false;
        path->beta = path->beta.cwiseProduct(bs.weight);
        path->prev_pdf = bs.pdf;
        path->prev_p = sp.p;
        path->prev_n = bsdf.normal();
        path->org = offset_origin(sp.p, sp.ng, bs.wi);
        path->dir = bs.wi;
        if (depth + 1 >= settings_.rr_start_depth && !survives_roulette(u_rr, &path->beta))
            return false;
        return path->beta.allFinite() && path->beta.maxCoeff() > 0;
    }

    // Ends dim paths with probability 1 − max(beta) (at most 0.95), and reweights survivors.
    static bool survives_roulette(double u_rr, Rgb* beta) {
        const float q = std::max(0.05f, 1.0f - beta->maxCoeff());
        if (u_rr < q) return false;
        *beta /= (1.0f - q);
        return true;
    }

    // Cycles' "clamp indirect": light that reaches a path's vertex after `bounces` ≥ 1 earlier
    // surface interactions is scaled down so its channels sum to at most the limit. Biased, but
    // it tames the fireflies of small bright lights seen through a bounce; 0 turns it off.
    // `bounces` counts the vertices before the one the light arrives at, whichever strategy
    // found it: a light that the first surface's BSDF sample hits (vertex 1) is that surface's
    // direct light, as its light sample is, and neither is clamped (Cycles counts the same).
    Rgb clamped(const Rgb& contribution, int bounces) const {
        if (bounces == 0 || !(settings_.clamp_indirect > 0)) return contribution;
        const float sum = contribution.cwiseAbs().sum();
        return sum > settings_.clamp_indirect ? Rgb(contribution * (settings_.clamp_indirect / sum))
                                              : contribution;
    }

    const FrameScene& scene_;
    const Camera& cam_;
    const LightSet& lights_;
    const Environment& env_;
    const Background& bg_;
    const RenderSettings& settings_;
};

// Non-finite radiance samples of a tile, or of the whole frame once the tiles are merged.
struct DroppedTally {
    std::int64_t count = 0;
    size_t first_pixel = std::numeric_limits<size_t>::max();  // row-major index
    int first_sample = -1;

    void add(size_t pixel, int sample, std::int64_t n = 1) {
        if (count == 0 || pixel < first_pixel) {
            first_pixel = pixel;
            first_sample = sample;
        }
        count += n;
    }
    void merge(const DroppedTally& other) {
        if (other.count > 0) add(other.first_pixel, other.first_sample, other.count);
    }
};

// A pixel's running estimate: the sum of its samples so far and how many it took (their moments,
// for adaptive sampling, are kept beside it in PixelMoments).
struct PixelSums {
    Rgb sum = Rgb::Zero();
    int taken = 0;
};

// One pixel's estimate is the mean of its samples. A sample whose radiance is not finite (NaN or
// infinite) is a bug or a broken asset, not noise: it counts as black, and is tallied so the
// caller can report it.
struct PixelRenderer {
    PathTracer tracer;
    std::vector<std::uint8_t> covered;  // by a projected bounding box, per pixel
    bool background_exact;              // the background is known without sampling
    const RenderSettings& settings;

    // Whether the pixel needs samples at all; if not, `value` is what it shows.
    bool needs_samples(int x, int y, Rgb* value) const {
        const size_t p = size_t(y) * tracer.width() + x;
        if (covered[p] || !background_exact) return true;
        // Nothing but the background can be seen here: exact without sampling.
        *value = tracer.background(Vec3::UnitZ(), x, y);
        return false;
    }

    // Samples [from, to) of pixel (x, y), added to `sums` (and `moments`, if given).
    void add_samples(int x, int y, int from, int to, PixelSums* sums, PixelMoments* moments,
                     DroppedTally* dropped) const {
        const size_t p = size_t(y) * tracer.width() + x;
        const PixelDimensionHashes hashes(
            hash_keys({settings.seed, std::uint64_t(RngPurpose::PixelSamples), settings.frame_key,
                       std::uint64_t(x), std::uint64_t(y)}));
        for (int s = from; s < to; ++s) {
            PixelSampler sampler(hashes, std::uint32_t(s));
            // Uncovered pixels see the environment only: look it up, trace nothing.
            const Rgb L =
                covered[p] ? tracer.trace(x, y, sampler) : tracer.trace_background(x, y, sampler);
            const bool finite = L.allFinite();
            if (finite)
                sums->sum += L;
            else
                dropped->add(p, s);
            if (moments) moments->add(finite ? L : Rgb::Zero());
        }
        sums->taken = to;
    }
};

// The image in passes of samples: every pixel takes the first min_spp, then the pixels still
// active take as many again, doubling, up to spp (one pass of spp without adaptive sampling).
// After each pass a pixel converges once its error is below the threshold, and stays active
// while it or one of its 8 neighbours has not converged, as Cycles keeps a pixel's neighbours
// going: a silhouette that a pixel's first samples all missed is found by the noisy pixels
// beside it. The passes are barriers and each pixel's samples depend only on (pixel, sample),
// so the image is the same whatever the thread count.
class SamplePasses {
  public:
    SamplePasses(const PixelRenderer& pixels, int width, int height)
        : pixels_(pixels),
          W_(width),
          H_(height),
          sums_(size_t(width) * height),
          active_(size_t(width) * height, 1) {
        if (pixels.settings.adaptive.enabled()) moments_.resize(sums_.size());
    }

    // Renders every pass into `img`; returns the non-finite samples, merged in a fixed order.
    DroppedTally run(RgbImage* img) {
        const RenderSettings& st = pixels_.settings;
        for (int y = 0; y < H_; ++y)
            for (int x = 0; x < W_; ++x) {
                const size_t p = size_t(y) * W_ + x;
                Rgb value;
                if (pixels_.needs_samples(x, y, &value)) continue;
                active_[p] = 0;
                img->linear[p] = value;
                if (!value.allFinite()) {
                    img->linear[p] = Rgb::Zero();
                    exact_dropped_.add(p, 0, st.spp);
                }
            }
        DroppedTally total = exact_dropped_;
        for (int from = 0, to = st.adaptive.pass_end(0, st.spp);;) {
            total_merge(pass(from, to), &total);
            if (to >= st.spp || !update_active()) break;
            from = to;
            to = st.adaptive.pass_end(from, st.spp);
        }
        for (size_t p = 0; p < sums_.size(); ++p) {
            if (sums_[p].taken == 0) continue;
            img->linear[p] = sums_[p].sum / float(sums_[p].taken);
            img->samples_per_pixel[p] = sums_[p].taken;
        }
        return total;
    }

  private:
    static void total_merge(const std::vector<DroppedTally>& tiles, DroppedTally* total) {
        for (const DroppedTally& tile : tiles) total->merge(tile);
    }

    // Samples [from, to) of every active pixel, in parallel over runs of the active pixels taken
    // tile by tile: the first pass keeps the tiles' locality, and the late passes, where few
    // pixels are left (silhouettes, highlights), still spread them over every thread instead of
    // leaving them to the few tiles they sit in. A run holds about kRunSamples samples; every
    // pixel's samples are its own, so the runs' bounds change no byte.
    std::vector<DroppedTally> pass(int from, int to) {
        const std::vector<size_t> pixels = active_in_tile_order();
        constexpr size_t kRunSamples = 4096;
        const size_t run = std::max<size_t>(1, kRunSamples / size_t(to - from));
        const size_t runs = (pixels.size() + run - 1) / run;
        std::vector<DroppedTally> dropped(runs);
        tbb::parallel_for(tbb::blocked_range<size_t>(0, runs), [&](const auto& range) {
            for (size_t r = range.begin(); r != range.end(); ++r)
                for (size_t k = r * run; k < std::min(pixels.size(), (r + 1) * run); ++k) {
                    const size_t p = pixels[k];
                    pixels_.add_samples(int(p % W_), int(p / W_), from, to, &sums_[p],
                                        moments_.empty() ? nullptr : &moments_[p], &dropped[r]);
                }
        });
        return dropped;
    }

    std::vector<size_t> active_in_tile_order() const {
        std::vector<size_t> pixels;
        for (int ty = 0; ty < H_; ty += kTile)
            for (int tx = 0; tx < W_; tx += kTile)
                for (int y = ty; y < std::min(H_, ty + kTile); ++y)
                    for (int x = tx; x < std::min(W_, tx + kTile); ++x) {
                        const size_t p = size_t(y) * W_ + x;
                        if (active_[p]) pixels.push_back(p);
                    }
        return pixels;
    }

    // Converged pixels, then the dilation described above; false once none is left active.
    bool update_active() {
        const AdaptiveSampling& adaptive = pixels_.settings.adaptive;
        std::vector<std::uint8_t> unconverged(active_.size(), 0);
        for (size_t p = 0; p < active_.size(); ++p)
            unconverged[p] =
                active_[p] && !(moments_[p].error(adaptive.error) < adaptive.noise_threshold);
        bool any = false;
        for (int y = 0; y < H_; ++y)
            for (int x = 0; x < W_; ++x) {
                std::uint8_t& a = active_[size_t(y) * W_ + x];
                if (!a) continue;
                bool keep = false;
                for (int ny = std::max(0, y - 1); ny <= std::min(H_ - 1, y + 1) && !keep; ++ny)
                    for (int nx = std::max(0, x - 1); nx <= std::min(W_ - 1, x + 1); ++nx)
                        keep |= unconverged[size_t(ny) * W_ + nx] != 0;
                a = keep;
                any |= keep;
            }
        return any;
    }

    const PixelRenderer& pixels_;
    int W_, H_;
    std::vector<PixelSums> sums_;
    std::vector<PixelMoments> moments_;  // adaptive sampling only
    std::vector<std::uint8_t> active_;   // still taking samples
    DroppedTally exact_dropped_;         // exact backgrounds that were not finite
};

// One line per frame, however many samples were dropped.
void warn_dropped(const RgbImage& img, int first_sample, std::int64_t samples) {
    warn("render", std::to_string(img.dropped_samples) + " of " + std::to_string(samples) +
                       " radiance samples were not finite (NaN or infinite) and were counted "
                       "as black; the first at pixel (" +
                       std::to_string(img.first_dropped_x) + ", " +
                       std::to_string(img.first_dropped_y) + "), sample " +
                       std::to_string(first_sample));
}

}  // namespace

std::vector<std::uint8_t> RgbImage::srgb8() const {
    std::vector<std::uint8_t> out(linear.size() * 3);
    for (size_t i = 0; i < linear.size(); ++i)
        for (int c = 0; c < 3; ++c) out[3 * i + c] = encode_srgb8(linear[i][c]);
    return out;
}

RgbImage render_rgb(const FrameScene& scene, const Camera& camera, const LightSet& lights,
                    const Environment& environment, const Background& background,
                    const RenderSettings& settings) {
    const int W = camera.width, H = camera.height;
    if (W <= 0 || H <= 0) throw Error("camera", "image size must be positive");
    if (!(camera.fx() > 0) || !(camera.fy() > 0) || !camera.K.allFinite())
        throw Error("camera", "focal lengths must be positive and finite");
    if (settings.spp < 1) throw Error("render", "samples per pixel must be at least 1");
    if (settings.max_depth < 1) throw Error("render", "max depth must be at least 1");
    if (settings.adaptive.enabled() && settings.adaptive.min_spp < 1)
        throw Error("render", "adaptive sampling's minimum samples per pixel must be at least 1");
    if (!(settings.adaptive.noise_threshold >= 0))
        throw Error("render", "adaptive sampling's noise threshold must not be negative");
    if (background.kind == Background::Kind::Image &&
        (!background.image || background.image->size() != size_t(W) * H))
        throw Error("render", "background image does not match the frame size");

    RgbImage img;
    img.width = W;
    img.height = H;
    img.linear.assign(size_t(W) * H, Rgb::Zero());
    img.samples_per_pixel.assign(size_t(W) * H, 0);
    const PixelRenderer pixels{
        PathTracer(scene, camera, lights, environment, background, settings),
        projected_coverage(scene, camera, true),
        background.kind != Background::Kind::Environment || environment.is_constant(), settings};
    // Tiles and passes merge in a fixed order, so the count and the first pixel ignore the
    // thread count.
    const DroppedTally total = SamplePasses(pixels, W, H).run(&img);
    img.dropped_samples = total.count;
    if (total.count > 0) {
        img.first_dropped_x = int(total.first_pixel % size_t(W));
        img.first_dropped_y = int(total.first_pixel / size_t(W));
        // Of the samples drawn: fewer than W·H·spp where adaptive sampling stopped pixels early.
        std::int64_t drawn = std::int64_t(W) * H * settings.spp;
        if (settings.adaptive.enabled())
            drawn = std::accumulate(img.samples_per_pixel.begin(), img.samples_per_pixel.end(),
                                    std::int64_t(0));
        warn_dropped(img, total.first_sample, std::max(drawn, total.count));
    }
    return img;
}

}  // namespace ov9d
