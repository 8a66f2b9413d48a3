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
#include "ov9d/symmetry/annotation_lock.h"
#include "ov9d/symmetry/proposal_annotation.h"

namespace ov9d {
namespace {

// Why the file at `path` must not be replaced, or "" if it may (absent, or still `proposed`);
// `*revision` gets the revision a replacement continues from (the old one + 1, so a page that
// loaded the old proposal cannot accept the new one unseen).
std::string reason_to_keep(const std::string& path, int* revision) {
    *revision = 0;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return "";
    try {
        const SymmetryAnnotation existing = read_symmetry_annotation(path);
        *revision = existing.revision + 1;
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
    int revision = 0;
    if (std::string why = reason_to_keep(path, &revision); !why.empty()) {
        out.result = ProposeResult::Kept;
        out.detail = why;
        return out;
    }
    const SteadyClock::time_point start = SteadyClock::now();
    try {
        if (!is_annotation_name(entry.name))
            throw Error(entry.mesh_path, "object name '" + entry.name +
                                             "' cannot name an annotation file (letters, digits, "
                                             "'_', '-', '.')");
        const Model model = load_model(entry.mesh_path, entry.unit_request());
        out.proposal = propose_symmetries(model.mesh, model.info.diameter_mm,
                                          hash_keys({string_key(entry.name)}), options.settings);
        SymmetryAnnotation a = annotation_from_proposal(entry.name, out.proposal, options.by, at);
        // Proposing took a while: a review may have been saved meanwhile. Decide again, under
        // the folder's lock, right before writing.
        const AnnotationFolderLock lock(options.out_dir);
        if (std::string why = reason_to_keep(path, &revision); !why.empty()) {
            out.result = ProposeResult::Kept;
            out.detail = why;
            return out;
        }
        a.revision = revision;
        write_symmetry_annotation(path, a);
        out.result = ProposeResult::Written;
    } catch (const Error& e) {
        out.result = ProposeResult::Failed;
        out.detail = e.what();
        warn(entry.mesh_path,
             std::string("no symmetry proposal for ") + entry.name + ": " + e.reason());
    } catch (const std::exception& e) {  // a library's own failure: this object only
        out.result = ProposeResult::Failed;
        out.detail = e.what();
        warn(entry.mesh_path,
             std::string("no symmetry proposal for ") + entry.name + ": " + e.what());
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
