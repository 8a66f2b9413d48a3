// One thing `ov9d check` found wrong (or worth saying) about a dataset: how bad, which check,
// which file, which image and instance.
#pragma once

#include <string>

namespace ov9d {

// Error: the dataset is wrong (exit code 1). Warning: suspicious but usable (an unreferenced
// file). Info: a check that could not run because an optional part is absent (no masks).
enum class Severity { Info, Warning, Error };

// "info", "warning", "error".
const char* severity_name(Severity s);

struct Finding {
    Severity severity = Severity::Error;
    std::string check;  // "nocs", "px_count_visib", "files", … (stable names for tools)
    std::string file;   // the file that is wrong: the dataset root joined with its path in it
    std::string scene;  // "<split>/<scene>", or "" for the dataset's own files
    int im_id = -1;     // -1: not about one image
    int gt_index = -1;  // -1: not about one instance
    std::string message;
};

// Deterministic report order: scene, image, instance, check, file, message (dataset-level
// findings, with scene "", first).
bool finding_less(const Finding& a, const Finding& b);

// "error: <file>: im <id> gt <g>: <message>"; im / gt left out when -1.
std::string format_finding(const Finding& f);

}  // namespace ov9d
