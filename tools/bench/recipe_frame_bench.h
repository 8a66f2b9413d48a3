// One recipe frame, ov9d's path tracer against Blender Cycles at equal RMSE (bench_multi_frame,
// bench_single_frame): each renderer against its own high-sample reference in 8-bit sRGB and
// against the common one (the float mean of the two), ov9d's RGB time to reach the RMSE Cycles
// reaches at each of its sample counts, and the two references side by side with their
// difference; then both with adaptive sampling against the same references (adaptive_comparison.h).
// The common reference means something only where the references agree to within their noise:
// with --lambert (the one surface model the two renderers share) they can. The frame itself is
// the caller's: how ov9d renders it and how it is written for cycles_multi.py.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "adaptive_comparison.h"
#include "ov9d/core/camera.h"
#include "ov9d/render/adaptive_sampling.h"
#include "srgb8_image.h"

namespace ov9d::bench {

struct Ov9dRun {
    double rgb_s = 0;
    Srgb8Image image;
    std::vector<int> samples_per_pixel;
};

struct RecipeFrameComparison {
    std::string bench_name;           // the BENCH lines' tag, e.g. multi_frame_equal_quality
    std::string adaptive_bench_name;  // e.g. multi_frame_adaptive_equal_quality
    std::vector<int> spp{16, 32, 64, 128};
    int ref_spp = 1024, cycles_ref_spp = 1024;
    std::string out_dir;
    std::string blender = "blender";
    std::string script = OV9D_SOURCE_DIR "/tools/bench/cycles_multi.py";
    bool no_cycles = false;
    bool cycles_ov9d_material = false;  // cycles_multi.py --ov9d-material
    bool lambert = false;               // both renderers Lambert (cycles_multi.py --lambert)
    std::string filter = "box1";        // matched pixel filter: box1 or bh1.5 (cycles_runner.h)
    AdaptiveComparison adaptive;
};

// `camera` at `width` pixels across, its intrinsics scaled with it (a short run of a recipe frame).
Camera scaled_to_width(const Camera& camera, int width);

// The comparison's command-line options (--spp, --ref-spp, --cycles-ref-spp, --out, --blender,
// --no-cycles, --cycles-ov9d-material, --lambert, --filter and add_adaptive_options'), shared
// by the recipe-frame benches.
// A caller renders ov9d with cycles_matched_filter(c.filter) and, with c.lambert, every surface
// without its specular lobe.
void add_comparison_options(CLI::App& app, RecipeFrameComparison* c);

// ov9d's frame at `spp` (with `adaptive` on: the most a pixel takes) and `seed`.
using RenderOv9d =
    std::function<Ov9dRun(int spp, std::uint64_t seed, const AdaptiveSampling& adaptive)>;

// Prints the sweep and the equal-quality tables; `export_scene()` writes the frame for Blender
// and returns the scene file. Returns the exit status.
int compare_with_cycles(const RecipeFrameComparison& c, const RenderOv9d& render_ov9d,
                        const std::function<std::string()>& export_scene);

}  // namespace ov9d::bench
