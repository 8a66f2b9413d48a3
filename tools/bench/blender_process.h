// Blender as a child process for the anchors (Cycles, its rigid-body world): one shell command,
// its output captured, and the `KEY_BENCH k=v …` line its script prints.
#pragma once

#include <string>

namespace ov9d::bench {

// The string quoted for /bin/sh.
std::string shell_quote(const std::string& s);

// Runs a shell command; returns its exit status with stdout + stderr in `output`.
int run_command(const std::string& command, std::string* output);

// True if `blender --version` runs.
bool blender_available(const std::string& blender);

// The first line of `output` that starts with `tag`; throws ov9d::Error with the whole output
// (Blender's traceback) if there is none or `status` is not 0.
std::string tagged_line(const std::string& output, int status, const std::string& tag);

// The number after " key=" in a tagged line; throws ov9d::Error naming the key if absent.
double field(const std::string& line, const std::string& key);

}  // namespace ov9d::bench
