// Runs the ov9d executable the way a user would and captures what it prints.
#pragma once

#include <string>

namespace ov9d::test {

struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

// `args` is appended to the ov9d path and run by /bin/sh.
CliResult run_ov9d(const std::string& args);

// A fresh empty directory under the system temp dir.
std::string make_temp_dir(const std::string& tag);

// Writes `text` to `path` (creating parent folders).
void write_text(const std::string& path, const std::string& text);

}  // namespace ov9d::test
