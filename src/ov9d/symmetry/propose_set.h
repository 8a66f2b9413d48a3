// `ov9d annotate propose`: a proposal for every object of a set, each written to
// <out>/<name>.json with status `proposed`. A file a person has reviewed (any other status, or
// one without a status: hand-written) is never overwritten; an object whose mesh fails to load
// is reported and skipped, the others still get theirs.
#pragma once

#include <string>
#include <vector>

#include "ov9d/core/object_info.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/symmetry/symmetry_proposal.h"

namespace ov9d {

struct ProposeOptions {
    std::string out_dir;
    std::string by;  // the proposer's name in the files ("ov9d 0.1.0 annotate propose")
    std::string at;  // status_at; empty: the current time
    ProposalSettings settings;
    bool progress = true;  // done/total, rate and ETA on stderr
    int threads = 0;       // 0: all cores; the proposals are the same for any count
};

enum class ProposeResult { Written, Kept, Failed };

struct ProposeOutcome {
    std::string name;
    ProposeResult result = ProposeResult::Written;
    std::string detail;         // Kept: the status found; Failed: the error
    SymmetryProposal proposal;  // Written only
    double seconds = 0;
};

struct ProposeReport {
    std::vector<ProposeOutcome> objects;  // in the set's order
    int count(ProposeResult r) const;
};

ProposeReport propose_annotations(const ObjectSet& set, const ProposeOptions& options);

// Now, as ISO 8601 UTC ("2026-12-17T02:00:00Z").
std::string utc_timestamp_now();

}  // namespace ov9d
