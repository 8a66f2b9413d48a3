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

namespace {

// What the samples are drawn from and scored on.
struct Correspondences {
    const std::vector<Vec3>& src;
    const std::vector<Vec3>& dst;
    double src_extent, dst_extent;  // bounding-box diagonals
    double tau2;                    // squared inlier threshold
};

// Three distinct indices below n.
void draw_sample(Rng& rng, int n, std::vector<int>* sample) {
    std::vector<int>& s = *sample;
    s[0] = int(rng.below(std::uint32_t(n)));
    do s[1] = int(rng.below(std::uint32_t(n)));
    while (s[1] == s[0]);
    do s[2] = int(rng.below(std::uint32_t(n)));
    while (s[2] == s[0] || s[2] == s[1]);
}

// Local optimisation: the inliers of a good sample give a better model than the sample.
void locally_optimise(const Correspondences& c, int steps, SimilarityTransform* model,
                      Score* score) {
    for (int step = 0; step < steps; ++step) {
        SimilarityTransform refined;
        if (!fit_similarity(c.src, c.dst, inliers_of(*model, c.src, c.dst, c.tau2), &refined))
            break;
        const Score rs = score_model(refined, c.src, c.dst, c.tau2);
        if (!(rs.cost < score->cost)) break;
        *model = refined;
        *score = rs;
    }
}

// The best model over samples drawn until the adaptive count (or the budget) is reached.
Score best_sampled_model(const Correspondences& c, const RansacOptions& options, Rng& rng,
                         SimilarityTransform* best, int* iterations) {
    const int n = int(c.src.size());
    Score best_score;
    int needed = options.max_iterations;
    std::vector<int> sample(3);
    while (*iterations < needed) {
        ++*iterations;
        draw_sample(rng, n, &sample);
        if (!well_spread(c.src[sample[0]], c.src[sample[1]], c.src[sample[2]], c.src_extent) ||
            !well_spread(c.dst[sample[0]], c.dst[sample[1]], c.dst[sample[2]], c.dst_extent))
            continue;
        SimilarityTransform model;
        if (!fit_similarity(c.src, c.dst, sample, &model)) continue;
        Score s = score_model(model, c.src, c.dst, c.tau2);
        if (!(s.cost < best_score.cost)) continue;
        locally_optimise(c, options.local_optimisation_steps, &model, &s);
        *best = model;
        best_score = s;
        needed = std::max(*iterations,
                          ransac_iterations_needed(double(s.inliers) / n, 3, options.confidence,
                                                   options.max_iterations));
    }
    return best_score;
}

// The final refits of `best` on its inliers until they no longer change; its inliers.
std::vector<int> refit_on_inliers(const Correspondences& c, int rounds, SimilarityTransform* best) {
    std::vector<int> inliers = inliers_of(*best, c.src, c.dst, c.tau2);
    for (int round = 0; round < rounds; ++round) {
        SimilarityTransform refit;
        if (!fit_similarity(c.src, c.dst, inliers, &refit)) break;
        std::vector<int> next = inliers_of(refit, c.src, c.dst, c.tau2);
        if (next.size() < 3) break;
        *best = refit;
        const bool same = next == inliers;
        inliers = std::move(next);
        if (same) break;
    }
    return inliers;
}

}  // namespace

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
    const Correspondences c{src, dst, src_extent, dst_extent, result.threshold * result.threshold};

    SimilarityTransform best;
    if (best_sampled_model(c, options, rng, &best, &result.iterations).inliers < 3) {
        result.status = FitStatus::NoConsensus;
        result.detail = "RANSAC found no model with 3 inliers in " +
                        std::to_string(result.iterations) + " samples";
        return result;
    }
    result.inliers = refit_on_inliers(c, options.refit_rounds, &best);
    result.status = FitStatus::Ok;
    result.dst_from_src = best;
    return result;
}

}  // namespace ov9d
