#include "ov9d/symmetry/symmetry_proposal.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <tbb/parallel_for.h>

#include "ov9d/symmetry/axis_candidates.h"
#include "ov9d/symmetry/axis_test.h"
#include "ov9d/symmetry/rotation_group.h"

namespace ov9d {
namespace {

constexpr double kDeg = M_PI / 180;

// A direction worth refining, with the order it held best at in a coarse screening.
struct Seed {
    Vec3 axis;
    int order = 2;
    double shape = 1;
};

// Coarse scores of `directions` at `orders` (0: continuous); those at most `threshold`, best
// first, one per `separation_rad` cone, at most `max_seeds`. Directions are scored in parallel
// and merged in their given order, so the seeds do not depend on the thread count.
std::vector<Seed> screen(const SymmetryScorer& scorer, const std::vector<Vec3>& directions,
                         const std::vector<int>& orders, ScoreLevel level, double threshold,
                         double separation_rad, size_t max_seeds, int* rotations_scored) {
    std::vector<Seed> best(directions.size());
    tbb::parallel_for(size_t(0), directions.size(), [&](size_t i) {
        const Vec3& d = directions[i];
        best[i] = {d, orders.front(), 2.0};
        for (int order : orders) {
            const double angle = order > 0 ? 2 * M_PI / order : continuous_test_angles()[0];
            const double shape = scorer.score(axis_angle(d, angle), level).shape;
            if (shape < best[i].shape) best[i] = {d, order, shape};
        }
    });
    *rotations_scored += static_cast<int>(2 * directions.size() * orders.size());
    std::vector<Seed> all;
    for (const Seed& s : best)
        if (s.shape <= threshold) all.push_back(s);
    std::stable_sort(all.begin(), all.end(),
                     [](const Seed& a, const Seed& b) { return a.shape < b.shape; });
    std::vector<Seed> kept;
    for (const Seed& s : all) {
        if (kept.size() >= max_seeds) break;
        bool near_kept = false;
        for (const Seed& k : kept)
            near_kept = near_kept || same_axis(k.axis, s.axis, separation_rad);
        if (!near_kept) kept.push_back(s);
    }
    return kept;
}

// Aligned scans have their axes on the model axes: keep those exact when they score as well.
Vec3 snapped_to_model_axis(const SymmetryScorer& scorer, const Vec3& axis, int order,
                           const ProposalSettings& settings) {
    for (const Vec3 model_axis : {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}) {
        if (!same_axis(axis, model_axis, 0.3 * kDeg)) continue;
        const double refined = axis_score(scorer, axis, order, ScoreLevel::Screen).shape;
        const double snapped = axis_score(scorer, model_axis, order, ScoreLevel::Screen).shape;
        if (snapped <= refined + 0.1 * settings.exact_shape) return model_axis;
    }
    return axis;
}

// The sign that makes the largest component positive, for readable files.
Vec3 canonical_sign(const Vec3& axis) {
    int largest = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(axis[i]) > std::abs(axis[largest]) + 1e-9) largest = i;
    return axis[largest] < 0 ? Vec3(-axis) : axis;
}

class AxisSearch {
  public:
    AxisSearch(const SymmetryScorer& scorer, const ProposalSettings& settings,
               SymmetryProposal* proposal)
        : scorer_(scorer), settings_(settings), proposal_(proposal) {}

    // Refines each seed that came near enough, tests it, and keeps it unless an axis already
    // found is the same. Seeds run in parallel, a few at a time, and their verdicts are kept in
    // seed order; once two continuous axes are found (every rotation holds) the rest are moot.
    void consider(const std::vector<Seed>& seeds, double step_rad) {
        constexpr size_t kBatch = 4;
        for (size_t first = 0; first < seeds.size() && !found_sphere(); first += kBatch) {
            const size_t n = std::min(kBatch, seeds.size() - first);
            std::vector<AxisVerdict> verdicts(n);
            std::vector<int> scored(n, 0);
            tbb::parallel_for(size_t(0), n, [&](size_t i) {
                const Seed& seed = seeds[first + i];
                Vec3 axis = seed.axis;
                if (seed.shape <= 2 * settings_.approximate_shape)
                    axis = refine_axis(scorer_, axis, seed.order, step_rad, &scored[i]);
                axis = canonical_sign(snapped_to_model_axis(scorer_, axis, seed.order, settings_));
                verdicts[i] = test_axis(scorer_, axis, settings_, &scored[i]);
            });
            for (size_t i = 0; i < n; ++i) {
                proposal_->rotations_scored += scored[i];
                if (verdicts[i].holds)
                    keep(verdicts[i].finding);
                else if (verdicts[i].best.shape < proposal_->nearest_rejected.shape)
                    proposal_->nearest_rejected = verdicts[i].best;
            }
        }
    }

    // Two continuous axes that differ: every rotation holds (a sphere), nothing more to find.
    bool found_sphere() const {
        for (size_t i = 0; i < found_.size(); ++i)
            for (size_t j = i + 1; j < found_.size(); ++j)
                if (found_[i].continuous() && found_[j].continuous()) return true;
        return false;
    }

    const std::vector<SymmetryAxisFinding>& found() const { return found_; }

  private:
    void keep(const SymmetryAxisFinding& f) {
        for (SymmetryAxisFinding& existing : found_) {
            // Distinct axes of orders up to 12 are at least 15° apart (the flips of a 12-fold
            // prism); nearer ones are the same axis found twice, one of them loosely.
            if (!same_axis(existing.axis, f.axis, 8 * kDeg)) continue;
            // Exact beats approximate, continuous beats discrete, a higher order a lower one,
            // then the better score.
            auto rank = [](const SymmetryAxisFinding& a) {
                return std::make_tuple(!a.approximate, a.continuous() ? 1000 : a.order,
                                       -a.score.shape);
            };
            if (rank(f) > rank(existing)) existing = f;
            return;
        }
        found_.push_back(f);
    }

    const SymmetryScorer& scorer_;
    const ProposalSettings& settings_;
    SymmetryProposal* proposal_;
    std::vector<SymmetryAxisFinding> found_;
};

std::vector<int> all_orders(int max_order) {
    std::vector<int> orders{0};
    for (int n = 2; n <= max_order; ++n) orders.push_back(n);
    return orders;
}

// Axes through the centroid: the model's and the principal axes, the sphere when the covariance
// cannot tell, else 180° flips perpendicular to every axis found.
std::vector<SymmetryAxisFinding> find_axes(const SymmetryScorer& scorer,
                                           const ProposalSettings& settings,
                                           SymmetryProposal* proposal) {
    AxisSearch search(scorer, settings, proposal);
    const AxisCandidates candidates = axis_candidates(scorer.moments());
    search.consider(
        screen(scorer, candidates.axes, all_orders(settings.max_order), ScoreLevel::Screen, 1e9,
               1e-3, candidates.axes.size(), &proposal->rotations_scored),
        1 * kDeg);
    if (search.found_sphere()) return search.found();
    if (candidates.isotropic) {
        // Primes suffice to find an axis: an n-fold axis is p-fold for each prime p dividing n
        // (and the orders of cubes and icosahedra are 2, 3, 4 and 5).
        search.consider(
            screen(scorer, candidates.sphere, {0, 2, 3, 5}, ScoreLevel::Coarse,
                   3 * settings.approximate_shape, 6 * kDeg, 12, &proposal->rotations_scored),
            3 * kDeg);
        return search.found();
    }
    const std::vector<SymmetryAxisFinding> main_axes = search.found();
    for (const SymmetryAxisFinding& a : main_axes)
        search.consider(
            screen(scorer, perpendicular_directions(a.axis, 180), {2}, ScoreLevel::Coarse,
                   3 * settings.approximate_shape, 4 * kDeg, 12, &proposal->rotations_scored),
            0.7 * kDeg);
    return search.found();
}

// The group's generators: the best axis of the highest order, then the axis not parallel to it
// that is best, then any other the group made so far misses (approximate axes found one by one
// do not close into a group of the right size; two generators do).
std::vector<Mat3> group_generators(const std::vector<SymmetryAxisFinding>& discrete) {
    std::vector<Mat3> generators;
    std::vector<Mat3> group{Mat3::Identity()};
    for (const SymmetryAxisFinding& d : discrete) {
        const Mat3 R = axis_angle(d.axis, 2 * M_PI / d.order);
        bool in_group = false;
        for (const Mat3& g : group)
            in_group = in_group || rotation_angle(g.transpose() * R) < 3 * kDeg;
        if (in_group) continue;
        generators.push_back(R);
        group = rotation_group(generators, 3 * kDeg);
    }
    return generators;
}

bool is_flip_of(const SymmetryAxisFinding& flip, const SymmetryAxisFinding& axis) {
    return flip.order == 2 && std::abs(flip.axis.dot(axis.axis)) < std::sin(2 * kDeg);
}

RigidTransform about_centroid(const Mat3& R, const Vec3& centroid) {
    return {R, centroid - R * centroid};
}

// Zeroes what rounding left of exact zeros, so aligned axes print as 0, 1 and -1.
Mat3 cleaned(Mat3 R) {
    for (int i = 0; i < 9; ++i)
        if (std::abs(R.data()[i]) < 1e-12) R.data()[i] = 0;
    return R;
}

// BOP's lists from the axes: a continuous axis with one flip across it, or the finite group
// the discrete axes generate, each element checked again.
void fill_bop_symmetries(const SymmetryScorer& scorer, const ProposalSettings& settings,
                         SymmetryProposal* p) {
    std::vector<SymmetryAxisFinding> continuous, discrete;
    for (const SymmetryAxisFinding& a : p->axes)
        (a.continuous() ? continuous : discrete).push_back(a);
    const Vec3& c = p->centroid_mm;
    if (continuous.size() >= 2) {
        // Two continuous axes: every rotation (a sphere). BOP lists axes, so list the model's.
        p->axes = {continuous[0], continuous[1]};
        for (const Vec3 axis : {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()})
            p->symmetries_continuous.push_back({axis, c});
    } else if (continuous.size() == 1) {
        p->symmetries_continuous.push_back({continuous[0].axis, c});
        std::vector<SymmetryAxisFinding> kept{continuous[0]};
        const SymmetryAxisFinding* best_flip = nullptr;
        for (const SymmetryAxisFinding& d : discrete)
            if (is_flip_of(d, continuous[0]) &&
                (!best_flip || d.score.shape < best_flip->score.shape))
                best_flip = &d;
        if (best_flip) {
            // Any flip across a continuous axis is as good as another: a model axis reads best.
            SymmetryAxisFinding flip = *best_flip;
            for (const Vec3 model_axis : {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}) {
                if (std::abs(model_axis.dot(continuous[0].axis)) > std::sin(0.3 * kDeg)) continue;
                const RotationScore s = axis_score(scorer, model_axis, 2);
                ++p->rotations_scored;
                if (s.shape <= flip.score.shape + 0.5 * settings.exact_shape) {
                    flip.axis = model_axis;
                    flip.score = s;
                    break;
                }
            }
            kept.push_back(flip);
            p->symmetries_discrete.push_back(
                about_centroid(cleaned(axis_angle(flip.axis, M_PI)), c));
            p->discrete_scores.push_back(flip.score);
        }
        p->axes = kept;
    } else if (!discrete.empty()) {
        const std::vector<Mat3> group = rotation_group(group_generators(discrete), 3 * kDeg);
        for (size_t i = 1; i < group.size(); ++i) {
            const RotationScore s = scorer.score(group[i]);
            ++p->rotations_scored;
            if (!holds_at(s, settings.approximate_shape)) {
                if (s.shape < p->nearest_rejected.shape) p->nearest_rejected = s;
                continue;
            }
            p->symmetries_discrete.push_back(about_centroid(cleaned(group[i]), c));
            p->discrete_scores.push_back(s);
        }
    }
    for (const SymmetryAxisFinding& a : p->axes) {
        p->approximate = p->approximate || a.approximate;
        p->texture_breaks = p->texture_breaks || a.texture_breaks;
    }
    for (const RotationScore& s : p->discrete_scores) {
        p->approximate = p->approximate || !holds_at(s, settings.exact_shape);
        p->texture_breaks =
            p->texture_breaks || (scorer.textured() && s.color > settings.texture_breaks_color);
    }
    p->symmetry_class = !p->symmetries_continuous.empty() ? SymmetryClass::Continuous
                        : !p->symmetries_discrete.empty() ? SymmetryClass::Discrete
                                                          : SymmetryClass::None;
}

}  // namespace

SymmetryProposal propose_symmetries(const Mesh& mesh, double diameter_mm, std::uint64_t key,
                                    const ProposalSettings& settings) {
    const SymmetryScorer scorer(mesh, diameter_mm, key, settings.scorer);
    SymmetryProposal p;
    p.centroid_mm = scorer.centroid_mm();
    p.shape_floor = scorer.shape_floor();
    // Main axes (continuous or of the highest order) first, flips after.
    p.axes = find_axes(scorer, settings, &p);
    std::stable_sort(p.axes.begin(), p.axes.end(),
                     [](const SymmetryAxisFinding& a, const SymmetryAxisFinding& b) {
                         const int ra = a.continuous() ? 1000 : a.order;
                         const int rb = b.continuous() ? 1000 : b.order;
                         return ra != rb ? ra > rb : a.score.shape < b.score.shape;
                     });
    fill_bop_symmetries(scorer, settings, &p);
    return p;
}

}  // namespace ov9d
