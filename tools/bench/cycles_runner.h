// Runs Blender Cycles on cycles_frame.py as a child process and collects what it reports.
#pragma once

#include <string>

#include "blender_process.h"
#include "ov9d/render/pixel_filter.h"
#include "srgb8_image.h"

namespace ov9d::bench {

struct CyclesSetup {
    std::string blender = "blender";
    std::string script;  // tools/bench/cycles_frame.py
    std::string mesh;
    std::string out_dir;  // one sub-folder per run
    // "box1" (a 1-pixel box, ov9d's default) or "bh1.5" (Blackman–Harris of 1.5 px, Cycles'
    // default) passed to the script as --filter; "" leaves the script's own choice.
    std::string filter;
    // > 0: Cycles' adaptive sampling at this noise threshold, the run's spp its most per pixel.
    double adaptive_threshold = 0;
    bool lambert = false;  // the script's --lambert: a Diffuse BSDF instead of its Principled
    // The script's --ov9d-material: ov9d's surface model built from Cycles nodes.
    bool ov9d_material = false;
    // The script's --linear-textures: Cycles filters textures in linear values, as ov9d does.
    bool linear_textures = false;
};

struct CyclesRun {
    int spp = 0;
    double render_s = 0;  // the script's render_s: bpy.ops.render.render (sync, BVH, sampling, PNG)
    double sampling_s = -1;  // the PNG's cycles render_time metadata (sampling only), −1 if absent
    double process_s = 0;    // the whole blender process, start to exit
    Srgb8Image image;
    std::string png;
};

// ov9d's pixel filter matching cycles_frame.py's --filter NAME: box1, a 1-pixel box; bh1.5,
// Cycles' default Blackman–Harris at filter_width 1.5, which Cycles doubles for this filter (a
// 3-pixel window: ov9d's width 3). Throws ov9d::Error naming `flag` for any other name.
PixelFilter cycles_matched_filter(const std::string& name, const std::string& flag);

CyclesSetup cycles_setup(const std::string& blender, const std::string& script,
                         const std::string& mesh, const std::string& out_dir,
                         const std::string& filter = "");

// Renders one frame at `spp` with the Standard view transform and `seed`; throws ov9d::Error
// (with Blender's output) if it fails.
CyclesRun run_cycles(const CyclesSetup& setup, int spp, int seed);

}  // namespace ov9d::bench
