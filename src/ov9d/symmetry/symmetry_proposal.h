// The machine's proposal of an object's rotational symmetries, for a person to confirm: which
// axes, which orders (2…12 or continuous), which 180° flips across a continuous axis, how well
// each holds in shape and in texture, and BOP's symmetries_discrete / symmetries_continuous.
#pragma once

#include <cstdint>
#include <vector>

#include "ov9d/core/object_info.h"
#include "ov9d/mesh/mesh.h"
#include "ov9d/symmetry/symmetry_score.h"

namespace ov9d {

// Shape scores are mean surface distances over the diameter (symmetry_score.h).
struct ProposalSettings {
    double exact_shape = 0.001;          // at most this: the symmetry holds
    double approximate_shape = 0.005;    // at most this: it holds loosely ("approximate")
    double texture_breaks_color = 0.04;  // a colour score above this: the texture breaks it
    int max_order = 12;
    ScorerSettings scorer;
};

// One symmetry axis through the centroid and what holds about it.
struct SymmetryAxisFinding {
    Vec3 axis = Vec3::UnitZ();  // unit, model frame
    int order = 0;              // n of an n-fold axis; 0: continuous
    RotationScore score;        // of the rotation by 2π/n; continuous: the worst of several angles
    bool approximate = false;
    bool texture_breaks = false;
    bool continuous() const { return order == 0; }
};

struct SymmetryProposal {
    std::vector<SymmetryAxisFinding> axes;            // main axes first, then the 2-fold flips
    std::vector<RigidTransform> symmetries_discrete;  // BOP: the group's other elements
    std::vector<ContinuousSymmetry> symmetries_continuous;  // BOP: axis, offset (mm)
    std::vector<RotationScore> discrete_scores;             // one per symmetries_discrete entry
    SymmetryClass symmetry_class = SymmetryClass::None;
    bool approximate = false;     // some listed symmetry holds only loosely
    bool texture_breaks = false;  // some listed shape symmetry is broken by the texture
    // The best score of a rotation tested and not kept: how near the object came to another
    // symmetry (an asymmetric object's margin).
    RotationScore nearest_rejected{1, 1, 1};
    double shape_floor = 0;  // the sampling's own mean distance, / diameter
    Vec3 centroid_mm = Vec3::Zero();
    int rotations_scored = 0;
};

// Proposes the symmetries of `mesh` (model frame, mm) with diameter `diameter_mm`; every random
// choice comes from `key`, so a proposal is reproducible.
SymmetryProposal propose_symmetries(const Mesh& mesh, double diameter_mm, std::uint64_t key,
                                    const ProposalSettings& settings = {});

}  // namespace ov9d
