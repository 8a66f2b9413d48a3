#include "ov9d/symmetry/propose_set.h"

#include <chrono>
#include <ctime>
#include <memory>
#include <optional>

#include <tbb/global_control.h>
#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/core/progress.h"
#include "ov9d/core/rng.h"
#include "ov9d/core/stopwatch.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/symmetry/annotation_file.h"
#include "ov9d/symmetry/proposal_annotation.h"

namespace ov9d {
namespace {

// Why the file at `path` must not be replaced, or "" if it may (absent, or still `proposed`).
std::string reason_to_keep(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return "";
    try {
        const SymmetryAnnotation existing = read_symmetry_annotation(path);
        if (existing.status == AnnotationStatus::Proposed) return "";
        return std::string("status ") + annotation_status_name(existing.status) +
               (existing.status_by.empty() ? "" : " by " + existing.status_by);
    } catch (const Error& e) {
        // A broken file may be somebody's unfinished edit: report it, do not replace it.
        return std::string("unreadable (") + e.what() + ")";
    }
}

ProposeOutcome propose_one(const ObjectEntry& entry, const ProposeOptions& options,
                           const std::string& at) {
    ProposeOutcome out;
    out.name = entry.name;
    const std::string path =
        (std::filesystem::path(options.out_dir) / (entry.name + ".json")).string();
    if (std::string why = reason_to_keep(path); !why.empty()) {
        out.result = ProposeResult::Kept;
        out.detail = why;
        return out;
    }
    const SteadyClock::time_point start = SteadyClock::now();
    try {
        const Model model = load_model(entry.mesh_path, entry.unit_request());
        out.proposal = propose_symmetries(model.mesh, model.info.diameter_mm,
                                          hash_keys({string_key(entry.name)}), options.settings);
        write_symmetry_annotation(
            path, annotation_from_proposal(entry.name, out.proposal, options.by, at));
        out.result = ProposeResult::Written;
    } catch (const Error& e) {
        out.result = ProposeResult::Failed;
        out.detail = e.what();
        warn(entry.mesh_path,
             std::string("no symmetry proposal for ") + entry.name + ": " + e.reason());
    }
    out.seconds = seconds_since(start);
    return out;
}

}  // namespace

int ProposeReport::count(ProposeResult r) const {
    int n = 0;
    for (const ProposeOutcome& o : objects) n += o.result == r;
    return n;
}

std::string utc_timestamp_now() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

ProposeReport propose_annotations(const ObjectSet& set, const ProposeOptions& options) {
    if (options.threads < 0) throw Error("--jobs", "must be 0 (all cores) or more");
    std::optional<tbb::global_control> threads;
    if (options.threads > 0)
        threads.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(options.threads));
    make_folders(options.out_dir);
    const std::string at = options.at.empty() ? utc_timestamp_now() : options.at;
    ProposeReport report;
    // One object at a time: each proposal is parallel inside, and the files appear in order.
    std::unique_ptr<Progress> progress;
    if (options.progress)
        progress = std::make_unique<Progress>("propose", set.objects.size(), "objects");
    for (const ObjectEntry& entry : set.objects) {
        report.objects.push_back(propose_one(entry, options, at));
        if (progress) progress->advance();
    }
    if (progress) progress->finish();
    return report;
}

}  // namespace ov9d
