#include "ov9d/eval/metrics.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

namespace ov9d {

const std::array<const char*, kMetricCount> kMetricNames = {
    "IoU25",  "IoU50",   "IoU75",     "5°2cm",      "5°5cm",
    "10°5cm", "10°10cm", "Rel 5°5cm", "Rel 10°5cm", "Rel 10°10cm"};

namespace {

constexpr std::array<double, 3> kIou = {0.25, 0.50, 0.75};
constexpr std::array<std::array<double, 2>, 4> kAbs = {{{5, 2}, {5, 5}, {10, 5}, {10, 10}}};
constexpr std::array<std::array<double, 2>, 3> kRel = {{{5, 5}, {10, 5}, {10, 10}}};

double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + mid, v.end());
    if (v.size() % 2) return v[mid];
    return 0.5 * (v[mid] + *std::max_element(v.begin(), v.begin() + mid));
}

// True when every symmetry of the objects keeps the origin where it is: then the translation
// distance between relative poses is at least the difference of their norms, which prunes
// the pairs.
bool norm_bounds_distance(const std::vector<const EvalInstance*>& posed,
                          const std::map<int, SymmetryModel>& symmetries) {
    for (const EvalInstance* e : posed) {
        const SymmetryModel& s = symmetries.at(e->obj_id);
        if (s.continuous && s.offset.cross(s.axis).norm() > 1e-9) return false;
        for (const RigidTransform& S : s.discrete)
            if (S.t.norm() > 1e-9) return false;
    }
    return true;
}

void relative_precision(const std::vector<const EvalInstance*>& group,
                        const std::map<int, SymmetryModel>& symmetries,
                        std::array<double, kMetricCount>* values) {
    const int n = int(group.size());
    for (std::size_t r = 0; r < kRel.size(); ++r)
        (*values)[7 + r] = n < 2 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    if (n < 2) return;
    std::vector<const EvalInstance*> posed;
    for (const EvalInstance* e : group)
        if (e->posed) posed.push_back(e);
    if (posed.size() < 2) return;
    // Sorted by the norm of the relative translation, so a j looks only at the k whose norm is
    // within the largest translation threshold of its own.
    std::sort(posed.begin(), posed.end(), [](const EvalInstance* a, const EvalInstance* b) {
        return a->relative.t.norm() < b->relative.t.norm();
    });
    std::vector<double> norms;
    for (const EvalInstance* e : posed) norms.push_back(e->relative.t.norm());
    const bool prune = norm_bounds_distance(posed, symmetries);
    const double window_mm = 10 * kRel.back()[1];
    std::vector<std::array<int, 3>> counts(posed.size(), {0, 0, 0});
    tbb::parallel_for(std::size_t(0), posed.size(), [&](std::size_t j) {
        const SymmetryModel& sym = symmetries.at(posed[j]->obj_id);
        std::size_t lo = 0, hi = posed.size();
        if (prune) {
            lo = std::lower_bound(norms.begin(), norms.end(), norms[j] - window_mm) - norms.begin();
            hi = std::upper_bound(norms.begin(), norms.end(), norms[j] + window_mm) - norms.begin();
        }
        for (std::size_t k = lo; k < hi; ++k) {
            if (k == j) continue;
            const PoseError d =
                symmetric_relative_distance(sym, posed[j]->relative, posed[k]->relative);
            for (std::size_t r = 0; r < kRel.size(); ++r)
                counts[j][r] += d.rotation_deg <= kRel[r][0] && d.translation_mm <= 10 * kRel[r][1];
        }
    });
    for (std::size_t r = 0; r < kRel.size(); ++r) {
        int best = 0;
        for (const auto& c : counts) best = std::max(best, c[r]);
        (*values)[7 + r] = double(best) / double(n - 1);
    }
}

}  // namespace

GroupMetrics group_metrics(const std::vector<const EvalInstance*>& group,
                           const std::map<int, SymmetryModel>& symmetries, int threads) {
    std::optional<tbb::global_control> limit;
    if (threads > 0)
        limit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    GroupMetrics m;
    m.instances = int(group.size());
    std::array<int, 7> pass{};
    std::vector<double> rot, trans;
    double iou_sum = 0;
    for (const EvalInstance* e : group) {
        if (!e->posed) continue;
        ++m.posed;
        for (std::size_t i = 0; i < kIou.size(); ++i) pass[i] += e->iou >= kIou[i];
        for (std::size_t i = 0; i < kAbs.size(); ++i)
            pass[3 + i] += e->rotation_deg <= kAbs[i][0] && e->translation_mm <= 10 * kAbs[i][1];
        rot.push_back(e->rotation_deg);
        trans.push_back(e->translation_mm / 10);
        iou_sum += e->iou;
    }
    const double n = std::max(1, m.instances);
    for (int i = 0; i < 7; ++i) m.values[i] = pass[i] / n;
    relative_precision(group, symmetries, &m.values);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.mean_rotation_deg =
        rot.empty() ? nan : std::accumulate(rot.begin(), rot.end(), 0.0) / rot.size();
    m.mean_translation_cm =
        trans.empty() ? nan : std::accumulate(trans.begin(), trans.end(), 0.0) / trans.size();
    m.median_rotation_deg = median(rot);
    m.median_translation_cm = median(trans);
    m.mean_iou = iou_sum / n;
    return m;
}

PrecisionCurves precision_curves(const std::vector<const EvalInstance*>& group) {
    PrecisionCurves c;
    for (int i = 0; i <= 100; ++i) c.iou.push_back(i / 100.0);
    for (int i = 0; i <= 120; ++i) c.rotation_deg.push_back(i * 0.5);
    for (int i = 0; i <= 100; ++i) c.translation_cm.push_back(i * 0.1);
    const double n = std::max<std::size_t>(1, group.size());
    auto fraction = [&](auto passes) {
        std::size_t k = 0;
        for (const EvalInstance* e : group) k += e->posed && passes(*e);
        return k / n;
    };
    for (double t : c.iou)
        c.iou_precision.push_back(fraction([t](const EvalInstance& e) { return e.iou >= t; }));
    for (double t : c.rotation_deg)
        c.rotation_precision.push_back(
            fraction([t](const EvalInstance& e) { return e.rotation_deg <= t; }));
    for (double t : c.translation_cm)
        c.translation_precision.push_back(
            fraction([t](const EvalInstance& e) { return e.translation_mm <= 10 * t; }));
    return c;
}

std::array<double, kMetricCount> mean_values(const std::vector<const GroupMetrics*>& groups) {
    std::array<double, kMetricCount> mean{};
    for (int i = 0; i < kMetricCount; ++i) {
        double sum = 0;
        int count = 0;
        for (const GroupMetrics* g : groups)
            if (!std::isnan(g->values[i])) sum += g->values[i], ++count;
        mean[i] = count ? sum / count : std::numeric_limits<double>::quiet_NaN();
    }
    return mean;
}

}  // namespace ov9d
