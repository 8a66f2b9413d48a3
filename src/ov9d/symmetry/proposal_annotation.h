// A proposal as an annotation file's content: the symmetries to review, status `proposed`.
#pragma once

#include <string>

#include "ov9d/symmetry/annotation_file.h"
#include "ov9d/symmetry/symmetry_proposal.h"

namespace ov9d {

// `by` names the proposer in status_by and proposal.by; `at` is status_at (ISO 8601, UTC).
SymmetryAnnotation annotation_from_proposal(const std::string& name, const SymmetryProposal& p,
                                            const std::string& by, const std::string& at);

}  // namespace ov9d
