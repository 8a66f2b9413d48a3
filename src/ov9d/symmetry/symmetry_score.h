// How well a rotation about the surface's centroid maps an object onto itself, in shape and in
// colour. Two independent samplings of the surface: a dense one in a k-d tree and a sparser one
// of queries. A query point is rotated and its nearest dense point looked up; the mean distance
// (both ways: R and R⁻¹) minus the same mean for the identity (the sampling's own floor), over
// the diameter, is the shape score; 0 is a perfect symmetry at any sampling density.
#pragma once

#include <cstdint>

#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"
#include "ov9d/symmetry/nearest_point.h"
#include "ov9d/symmetry/surface_samples.h"

namespace ov9d {

struct RotationScore {
    // Mean surface distance added by the rotation, / diameter; slightly negative when the
    // rotated points happen to fall nearer than the unrotated ones.
    double shape = 0;
    // Fraction of query points added that land farther than kFarFraction × diameter from the
    // surface: a part that does not map (a spout, a handle) where the mean alone is forgiving.
    double far = 0;
    double color = 0;  // mean colour difference added (sRGB in [0, 1], averaged over channels)
};

struct ScorerSettings {
    int dense_points = 20000;
    int query_points = 2000;
};

// How many query points a score uses: few to screen many candidates, all to decide.
enum class ScoreLevel { Coarse, Screen, Full };

class SymmetryScorer {
  public:
    // Samples `mesh` (model frame, mm) from streams derived from `key`.
    SymmetryScorer(const Mesh& mesh, double diameter_mm, std::uint64_t key,
                   const ScorerSettings& settings = {});

    // The score of `R` about centroid(), from a prefix of the query points (a prefix is itself a
    // uniform sample): 128 at Coarse, 400 at Screen, all at Full. Thread-safe.
    RotationScore score(const Mat3& R, ScoreLevel level = ScoreLevel::Full) const;

    static constexpr double kFarFraction = 0.025;

    const Vec3& centroid_mm() const { return moments_.centroid_mm; }
    const SurfaceMoments& moments() const { return moments_; }
    double diameter_mm() const { return diameter_mm_; }
    bool textured() const { return textured_; }
    // The identity's mean distance over the diameter: the sampling floor subtracted above.
    double shape_floor() const { return floor_[static_cast<int>(ScoreLevel::Full)].shape; }

  private:
    int query_count(ScoreLevel level) const;
    // Mean distance (/ diameter), far fraction and colour difference from the rotated queries
    // to their nearest dense points, without the floor subtracted.
    RotationScore one_way(const Mat3& R, int queries) const;

    SurfaceMoments moments_;
    double diameter_mm_;
    bool textured_;
    SurfaceSamples queries_;
    std::vector<Eigen::Vector3f> dense_colors_;
    NearestPointIndex dense_;
    RotationScore floor_[3];  // the identity's one_way at each level
};

}  // namespace ov9d
