#include "cycles_runner.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bench_timing.h"
#include "blender_process.h"
#include "ov9d/core/error.h"

namespace ov9d::bench {
namespace {

// Blender's time code, "[HH:]MM:SS.ss", in seconds; −1 if empty.
double parse_timecode(const std::string& s) {
    if (s.empty()) return -1;
    double total = 0;
    std::stringstream in(s);
    std::string part;
    while (std::getline(in, part, ':')) total = total * 60.0 + std::stod(part);
    return total;
}

}  // namespace

CyclesSetup cycles_setup(const std::string& blender, const std::string& script,
                         const std::string& mesh, const std::string& out_dir,
                         const std::string& filter) {
    CyclesSetup s;
    s.blender = blender;
    s.script = script;
    s.mesh = mesh;
    s.out_dir = out_dir;
    s.filter = filter;
    return s;
}

PixelFilter cycles_matched_filter(const std::string& name, const std::string& flag) {
    if (name == "box1") return PixelFilter();
    if (name == "bh1.5") return PixelFilter(PixelFilter::Kind::BlackmanHarris, 3.0);
    throw Error(flag, "must be box1 or bh1.5, not " + name);
}

CyclesRun run_cycles(const CyclesSetup& setup, int spp, int seed) {
    const std::string adaptive =
        setup.adaptive_threshold > 0 ? fmt(setup.adaptive_threshold, 3) : std::string();
    const std::string dir =
        setup.out_dir + "/cycles_spp" + std::to_string(spp) + "_seed" + std::to_string(seed) +
        (setup.filter.empty() ? "" : "_" + setup.filter) +
        (adaptive.empty() ? "" : "_adaptive" + adaptive) + (setup.lambert ? "_lambert" : "") +
        (setup.ov9d_material ? "_ov9dmaterial" : "") + (setup.linear_textures ? "_lineartex" : "");
    std::filesystem::create_directories(dir);
    const std::string command =
        shell_quote(setup.blender) + " -b --factory-startup --python " + shell_quote(setup.script) +
        " -- " + shell_quote(setup.mesh) + " " + shell_quote(dir) + " " + std::to_string(spp) +
        " --standard --seed " + std::to_string(seed) +
        (setup.filter.empty() ? "" : " --filter " + setup.filter) +
        (adaptive.empty() ? "" : " --adaptive " + adaptive) + (setup.lambert ? " --lambert" : "") +
        (setup.ov9d_material ? " --ov9d-material" : "") +
        (setup.linear_textures ? " --linear-textures" : "");
    std::string output;
    const auto t0 = Clock::now();
    const int status = run_command(command, &output);
    CyclesRun run;
    run.process_s = seconds_since(t0);
    const std::string line = tagged_line(output, status, "CYCLES_BENCH");
    run.spp = spp;
    run.render_s = field(line, "render_s");
    run.png = dir + "/cycles.png";
    run.sampling_s = parse_timecode(read_image_attribute(run.png, "cycles.ViewLayer.render_time"));
    run.image = read_srgb8(run.png);
    return run;
}

}  // namespace ov9d::bench
