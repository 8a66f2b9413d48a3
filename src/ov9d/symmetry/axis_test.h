// One candidate axis through the centroid, tested: its score at every order and for continuous
// rotation, the order that holds, and a local search that moves the axis to where it holds best.
#pragma once

#include <array>
#include <vector>

#include "ov9d/symmetry/symmetry_proposal.h"
#include "ov9d/symmetry/symmetry_score.h"

namespace ov9d {

// Generic angles for the continuous test: k times the golden angle, far from the multiples of
// 2π/n for small n, so a discrete axis fails at some of them.
const std::vector<double>& continuous_test_angles();

// The score of rotating by 2π/order about `axis` (order 0: the worst over the continuous test
// angles).
RotationScore axis_score(const SymmetryScorer& scorer, const Vec3& axis, int order,
                         ScoreLevel level = ScoreLevel::Full);

// Whether a score is within `shape` and its far fraction within the matching bound.
bool holds_at(const RotationScore& score, double shape);

// Moves `axis` over the sphere to a local minimum of the shape score at `order` (a pattern
// search from `step_rad` down to 0.005°, at ScoreLevel::Screen).
Vec3 refine_axis(const SymmetryScorer& scorer, const Vec3& axis, int order, double step_rad,
                 int* rotations_scored);

// The verdict on one axis: the order that holds (continuous, or the largest exact n, or loosely),
// or not holding at all.
struct AxisVerdict {
    bool holds = false;
    SymmetryAxisFinding finding;
    RotationScore best;  // the best score at any order, kept or not
};
AxisVerdict test_axis(const SymmetryScorer& scorer, const Vec3& axis,
                      const ProposalSettings& settings, int* rotations_scored);

}  // namespace ov9d
