#include "ov9d/symmetry/symmetry_score.h"

#include <algorithm>

#include "ov9d/core/error.h"
#include "ov9d/core/rng.h"

namespace ov9d {
namespace {

SurfaceSamples dense_samples(const Mesh& mesh, std::uint64_t key, int count) {
    return sample_surface(mesh, count, hash_keys({key, 1}));
}

}  // namespace

SymmetryScorer::SymmetryScorer(const Mesh& mesh, double diameter_mm, std::uint64_t key,
                               const ScorerSettings& settings)
    : moments_(surface_moments(mesh)),
      diameter_mm_(diameter_mm),
      textured_(mesh.textured()),
      queries_(sample_surface(mesh, settings.query_points, hash_keys({key, 2}))),
      dense_([&] {
          SurfaceSamples dense = dense_samples(mesh, key, settings.dense_points);
          dense_colors_ = std::move(dense.colors01);
          return std::move(dense.points_mm);
      }()) {
    if (!(diameter_mm > 0)) throw Error(mesh.source, "has no extent to score symmetries on");
    for (ScoreLevel level : {ScoreLevel::Coarse, ScoreLevel::Screen, ScoreLevel::Full})
        floor_[static_cast<int>(level)] = one_way(Mat3::Identity(), query_count(level));
}

int SymmetryScorer::query_count(ScoreLevel level) const {
    const int all = static_cast<int>(queries_.points_mm.size());
    switch (level) {
        case ScoreLevel::Coarse:
            return std::min(all, 128);
        case ScoreLevel::Screen:
            return std::min(all, 400);
        case ScoreLevel::Full:
            break;
    }
    return all;
}

RotationScore SymmetryScorer::one_way(const Mat3& R, int n) const {
    const Eigen::Matrix3f Rf = R.cast<float>();
    const Eigen::Vector3f c = moments_.centroid_mm.cast<float>();
    const double far_mm = kFarFraction * diameter_mm_;
    const float far_sq = static_cast<float>(far_mm * far_mm);
    double sum_distance = 0, sum_color = 0;
    int far = 0;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3f moved = Rf * (queries_.points_mm[i] - c) + c;
        float d2 = 0;
        const int j = dense_.nearest(moved, &d2);
        sum_distance += std::sqrt(static_cast<double>(d2));
        far += d2 > far_sq;
        sum_color += (queries_.colors01[i] - dense_colors_[j]).cwiseAbs().sum() / 3.0;
    }
    return {sum_distance / n / diameter_mm_, double(far) / n, sum_color / n};
}

RotationScore SymmetryScorer::score(const Mat3& R, ScoreLevel level) const {
    const int n = query_count(level);
    const RotationScore forward = one_way(R, n);
    const RotationScore back = one_way(R.transpose(), n);
    const RotationScore& floor = floor_[static_cast<int>(level)];
    RotationScore s;
    // Not clamped at 0: searches need the slope below the floor too.
    s.shape = 0.5 * (forward.shape + back.shape) - floor.shape;
    s.far = std::max(0.0, 0.5 * (forward.far + back.far) - floor.far);
    s.color = std::max(0.0, 0.5 * (forward.color + back.color) - floor.color);
    return s;
}

}  // namespace ov9d
