// The RGB pass: unidirectional path tracing with next-event estimation and multiple importance
// sampling (power heuristic), Russian roulette, a box or Blackman–Harris pixel filter and, if
// asked, adaptive sampling. Each pixel's samples depend only on (seed, frame key, pixel,
// sample), and how many it takes only on those samples, and tiles run in parallel on oneTBB, so
// any thread count gives the same bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "ov9d/core/camera.h"
#include "ov9d/render/adaptive_sampling.h"
#include "ov9d/render/color.h"
#include "ov9d/render/environment.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/lights.h"
#include "ov9d/render/pixel_filter.h"

namespace ov9d {

struct RenderSettings {
    int spp = 64;
    int max_depth = 8;       // surface interactions per path
    int rr_start_depth = 3;  // Russian roulette from this bounce on
    std::uint64_t seed = 0;
    std::uint64_t frame_key = 0;  // distinguishes frames that share a seed
    float clamp_indirect = 0;     // > 0: Cycles' "Clamp Indirect" (its default is 10); 0 = off
    bool lights_visible_to_camera = true;  // false: rect lights only light, as Cycles' lamps
    PixelFilter filter;                    // where in the image plane a pixel's samples fall
    AdaptiveSampling adaptive;             // off by default; on, spp is the most a pixel takes
};

// What camera rays that leave the scene see: the environment itself, a constant colour, or an
// image (linear RGB, the frame's size, row 0 at the top).
struct Background {
    enum class Kind { Environment, Constant, Image } kind = Kind::Environment;
    Rgb color = Rgb::Zero();
    const std::vector<Rgb>* image = nullptr;
};

struct RgbImage {
    int width = 0;
    int height = 0;
    std::vector<Rgb> linear;  // row-major, row 0 at the top
    // Samples whose radiance was not finite (NaN or infinite), counted as black: a bug or a
    // broken asset, never noise. render_rgb warns once per frame when there are any.
    std::int64_t dropped_samples = 0;
    int first_dropped_x = -1, first_dropped_y = -1;  // first such pixel in row-major order
    // Samples each pixel took, row-major: spp, or fewer where adaptive sampling stopped early;
    // 0 where the pixel sees only a background known without sampling.
    std::vector<int> samples_per_pixel;

    // 8-bit sRGB, 3 channels interleaved.
    std::vector<std::uint8_t> srgb8() const;
};

RgbImage render_rgb(const FrameScene& scene, const Camera& camera, const LightSet& lights,
                    const Environment& environment, const Background& background,
                    const RenderSettings& settings);

}  // namespace ov9d
