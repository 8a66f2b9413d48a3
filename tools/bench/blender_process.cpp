#include "blender_process.h"

#include <cstdio>

#include "ov9d/core/error.h"

namespace ov9d::bench {

std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

int run_command(const std::string& command, std::string* output) {
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return -1;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) output->append(buf, n);
    return pclose(pipe);
}

bool blender_available(const std::string& blender) {
    std::string out;
    return run_command(shell_quote(blender) + " --version", &out) == 0 &&
           out.find("Blender") != std::string::npos;
}

std::string tagged_line(const std::string& output, int status, const std::string& tag) {
    const size_t at = output.find(tag);
    if (status != 0 || at == std::string::npos)
        throw Error("blender", "failed (status " + std::to_string(status) + "), no " + tag +
                                   " line:\n" + output);
    return output.substr(at, output.find('\n', at) - at);
}

double field(const std::string& line, const std::string& key) {
    const size_t at = line.find(" " + key + "=");
    if (at == std::string::npos) throw Error("blender", "no " + key + " in: " + line);
    return std::stod(line.substr(at + key.size() + 2));
}

}  // namespace ov9d::bench
