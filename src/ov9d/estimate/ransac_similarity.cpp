#include "ov9d/estimate/ransac_similarity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

namespace ov9d {
namespace {

struct Score {
    double cost = std::numeric_limits<double>::infinity();  // Σ min(r², τ²)
    int inliers = 0;
};

Score score_model(const SimilarityTransform& m, const std::vector<Vec3>& src,
                  const std::vector<Vec3>& dst, double tau2) {
    const Mat3 A = m.s * m.R;
    Score s;
    s.cost = 0;
    for (std::size_t i = 0; i < src.size(); ++i) {
        const double r2 = (A * src[i] + m.t - dst[i]).squaredNorm();
        if (r2 < tau2) {
            s.cost += r2;
            ++s.inliers;
        } else {
            s.cost += tau2;
        }
    }
    return s;
}

std::vector<int> inliers_of(const SimilarityTransform& m, const std::vector<Vec3>& src,
                            const std::vector<Vec3>& dst, double tau2) {
    const Mat3 A = m.s * m.R;
    std::vector<int> in;
    for (std::size_t i = 0; i < src.size(); ++i)
        if ((A * src[i] + m.t - dst[i]).squaredNorm() < tau2) in.push_back(int(i));
    return in;
}

double bbox_diagonal(const std::vector<Vec3>& points) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Vec3& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

// Three points that span a triangle of a reasonable area for their extent.
bool well_spread(const Vec3& a, const Vec3& b, const Vec3& c, double extent) {
    return (b - a).cross(c - a).norm() > 1e-6 * extent * extent;
}

}  // namespace

// GCC 12 sees that Eigen's JacobiSVD returns early, its singular values unset, on a non-finite
// input, not that cov is checked finite first.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
bool fit_similarity(const std::vector<Vec3>& src, const std::vector<Vec3>& dst,
                    const std::vector<int>& subset, SimilarityTransform* out) {
    // Umeyama (1991) from the moments, in two passes over the points and without allocating:
    // Eigen::umeyama builds centred 3×N copies, and in RANSAC's inner loop those allocations
    // cost more than the arithmetic. Eigen's fixed-size SVD does the 3×3 part.
    const std::size_t n = subset.empty() ? src.size() : subset.size();
    if (n < 3) return false;
    auto index = [&](std::size_t k) { return subset.empty() ? k : std::size_t(subset[k]); };
    Vec3 mean_src = Vec3::Zero(), mean_dst = Vec3::Zero();
    for (std::size_t k = 0; k < n; ++k) {
        mean_src += src[index(k)];
        mean_dst += dst[index(k)];
    }
    mean_src /= double(n);
    mean_dst /= double(n);
    Mat3 cov = Mat3::Zero();
    double var_src = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const Vec3 a = src[index(k)] - mean_src, b = dst[index(k)] - mean_dst;
        cov.noalias() += b * a.transpose();
        var_src += a.squaredNorm();
    }
    cov /= double(n);
    var_src /= double(n);
    if (!(var_src > 0) || !cov.allFinite()) return false;
    // Square: no QR preconditioning needed.
    const Eigen::JacobiSVD<Mat3, Eigen::NoQRPreconditioner> svd(
        cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Vec3& sigma = svd.singularValues();
    const double d2 = svd.matrixU().determinant() * svd.matrixV().determinant() < 0 ? -1.0 : 1.0;
    const Vec3 d(1.0, 1.0, d2);
    const double s = (sigma[0] + sigma[1] + d2 * sigma[2]) / var_src;
    if (!(s > 0) || !std::isfinite(s)) return false;
    out->R = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
    out->s = s;
    out->t = mean_dst - s * (out->R * mean_src);
    return true;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

int ransac_iterations_needed(double inlier_ratio, int sample_size, double confidence,
                             int max_iterations) {
    const double all_in = std::pow(std::clamp(inlier_ratio, 0.0, 1.0), sample_size);
    if (all_in >= 1.0 - 1e-12) return 1;
    if (all_in <= 0.0) return max_iterations;
    const double n = std::ceil(std::log(1.0 - confidence) / std::log1p(-all_in));
    return int(std::clamp(n, 1.0, double(max_iterations)));
}

RansacResult ransac_similarity(const std::vector<Vec3>& src, const std::vector<Vec3>& dst,
                               const RansacOptions& options, Rng& rng) {
    RansacResult result;
    const int n = int(src.size());
    if (n < 3 || dst.size() != src.size()) {
        result.status = FitStatus::TooFewPoints;
        result.detail = "fewer than 3 correspondences (" + std::to_string(n) + ")";
        return result;
    }
    const double dst_extent = bbox_diagonal(dst), src_extent = bbox_diagonal(src);
    if (!(dst_extent > 0) || !(src_extent > 0) || !std::isfinite(dst_extent) ||
        !std::isfinite(src_extent)) {
        result.status = FitStatus::DegeneratePoints;
        result.detail = "the points have no extent";
        return result;
    }
    result.threshold = options.inlier_threshold * dst_extent;
    const double tau2 = result.threshold * result.threshold;

    SimilarityTransform best;
    Score best_score;
    int needed = options.max_iterations;
    std::vector<int> sample(3);
    while (result.iterations < needed) {
        ++result.iterations;
        // Three distinct indices.
        sample[0] = int(rng.below(std::uint32_t(n)));
        do sample[1] = int(rng.below(std::uint32_t(n)));
        while (sample[1] == sample[0]);
        do sample[2] = int(rng.below(std::uint32_t(n)));
        while (sample[2] == sample[0] || sample[2] == sample[1]);
        if (!well_spread(src[sample[0]], src[sample[1]], src[sample[2]], src_extent) ||
            !well_spread(dst[sample[0]], dst[sample[1]], dst[sample[2]], dst_extent))
            continue;
        SimilarityTransform model;
        if (!fit_similarity(src, dst, sample, &model)) continue;
        Score s = score_model(model, src, dst, tau2);
        if (!(s.cost < best_score.cost)) continue;
        // Local optimisation: the inliers of a good sample give a better model than the sample.
        for (int step = 0; step < options.local_optimisation_steps; ++step) {
            SimilarityTransform refined;
            if (!fit_similarity(src, dst, inliers_of(model, src, dst, tau2), &refined)) break;
            const Score rs = score_model(refined, src, dst, tau2);
            if (!(rs.cost < s.cost)) break;
            model = refined;
            s = rs;
        }
        best = model;
        best_score = s;
        needed = std::max(result.iterations,
                          ransac_iterations_needed(double(s.inliers) / n, 3, options.confidence,
                                                   options.max_iterations));
    }
    if (best_score.inliers < 3) {
        result.status = FitStatus::NoConsensus;
        result.detail = "RANSAC found no model with 3 inliers in " +
                        std::to_string(result.iterations) + " samples";
        return result;
    }
    std::vector<int> inliers = inliers_of(best, src, dst, tau2);
    for (int round = 0; round < options.refit_rounds; ++round) {
        SimilarityTransform refit;
        if (!fit_similarity(src, dst, inliers, &refit)) break;
        std::vector<int> next = inliers_of(refit, src, dst, tau2);
        if (next.size() < 3) break;
        best = refit;
        const bool same = next == inliers;
        inliers = std::move(next);
        if (same) break;
    }
    result.status = FitStatus::Ok;
    result.dst_from_src = best;
    result.inliers = std::move(inliers);
    return result;
}

}  // namespace ov9d
