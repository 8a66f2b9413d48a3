#include "cycles_runner.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bench_timing.h"
#include "ov9d/core/error.h"

namespace ov9d::bench {
namespace {

std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs a shell command, returns its exit status and puts stdout + stderr in `output`.
int run_command(const std::string& command, std::string* output) {
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return -1;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) output->append(buf, n);
    return pclose(pipe);
}

// "key=value" from the CYCLES_BENCH line.
double field(const std::string& line, const std::string& key) {
    const size_t at = line.find(" " + key + "=");
    if (at == std::string::npos) throw Error("cycles", "no " + key + " in: " + line);
    return std::stod(line.substr(at + key.size() + 2));
}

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

bool blender_available(const std::string& blender) {
    std::string out;
    return run_command(shell_quote(blender) + " --version", &out) == 0 &&
           out.find("Blender") != std::string::npos;
}

CyclesRun run_cycles(const CyclesSetup& setup, int spp, int seed) {
    const std::string dir =
        setup.out_dir + "/cycles_spp" + std::to_string(spp) + "_seed" + std::to_string(seed);
    std::filesystem::create_directories(dir);
    const std::string command = shell_quote(setup.blender) + " -b --factory-startup --python " +
                                shell_quote(setup.script) + " -- " + shell_quote(setup.mesh) + " " +
                                shell_quote(dir) + " " + std::to_string(spp) +
                                " --standard --seed " + std::to_string(seed);
    std::string output;
    const auto t0 = Clock::now();
    const int status = run_command(command, &output);
    CyclesRun run;
    run.process_s = seconds_since(t0);
    const size_t at = output.find("CYCLES_BENCH");
    if (status != 0 || at == std::string::npos)
        throw Error("cycles", "blender failed (status " + std::to_string(status) + "):\n" + output);
    const std::string line = output.substr(at, output.find('\n', at) - at);
    run.spp = spp;
    run.render_s = field(line, "render_s");
    run.png = dir + "/cycles.png";
    run.sampling_s = parse_timecode(read_image_attribute(run.png, "cycles.ViewLayer.render_time"));
    run.image = read_srgb8(run.png);
    return run;
}

}  // namespace ov9d::bench
