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

// What a relative pose rel = gt⁻¹ ∘ pred keeps under one symmetry model, per discrete copy
// S ∘ rel (identity first), as the 7 numbers a pair's distance needs: its rotation as a
// quaternion (w, x, y, z) and its translation (no continuous symmetry), or the axis seen from
// the predicted frame and the origin's (height, radius) about the axis (continuous), padded.
// symmetric_relative_distance is the same distance, written plainly.
using Feature = std::array<double, 7>;

Feature rel_feature(const SymmetryModel& sym, const RigidTransform& S, const RigidTransform& rel) {
    const RigidTransform b = S * rel;
    if (sym.continuous) {
        const Vec3 a = b.R.transpose() * sym.axis;
        const Vec3 d = b.t - sym.offset;
        const double h = sym.axis.dot(d);
        return {a.x(), a.y(), a.z(), h, (d - h * sym.axis).norm(), 0, 0};
    }
    const Eigen::Quaterniond q(b.R);
    return {q.w(), q.x(), q.y(), q.z(), b.t.x(), b.t.y(), b.t.z()};
}

// One symmetry model's candidates, structure of arrays: value[copy][field][candidate], so the
// loop over candidates runs over contiguous numbers — in single precision, which halves the
// memory the O(N²) loop streams (cosines near 1 keep ~1e-7: a hair off a threshold of
// cos 2.5° ≈ 0.99905).
struct Candidates {
    bool continuous = false;
    std::vector<int> instance;  // index into the posed list
    std::vector<std::array<std::vector<float>, 7>> value;
};

// Every posed instance's features under the symmetry models of the group's objects: a pair
// (j, k) is measured under k's model, so each model's candidates are the instances of its
// objects (under each discrete copy), and every instance's copy-0 feature under every model is
// the reference.
struct RelativeFeatures {
    std::map<int, int> model_of_obj;  // obj_id → index into models
    std::vector<const SymmetryModel*> models;
    std::vector<Candidates> candidates;           // per model
    std::vector<std::vector<Feature>> reference;  // [model][posed instance]
};

RelativeFeatures relative_features(const std::vector<const EvalInstance*>& posed,
                                   const std::map<int, SymmetryModel>& symmetries) {
    RelativeFeatures r;
    for (const EvalInstance* e : posed)
        if (r.model_of_obj.emplace(e->obj_id, int(r.models.size())).second)
            r.models.push_back(&symmetries.at(e->obj_id));
    r.candidates.resize(r.models.size());
    r.reference.assign(r.models.size(), std::vector<Feature>(posed.size()));
    for (std::size_t m = 0; m < r.models.size(); ++m) {
        r.candidates[m].continuous = r.models[m]->continuous;
        r.candidates[m].value.resize(r.models[m]->discrete.size());
        for (std::size_t i = 0; i < posed.size(); ++i)
            r.reference[m][i] =
                rel_feature(*r.models[m], r.models[m]->discrete[0], posed[i]->relative);
    }
    for (std::size_t k = 0; k < posed.size(); ++k) {
        const int m = r.model_of_obj.at(posed[k]->obj_id);
        Candidates& c = r.candidates[m];
        c.instance.push_back(int(k));
        for (std::size_t s = 0; s < r.models[m]->discrete.size(); ++s) {
            const Feature f =
                rel_feature(*r.models[m], r.models[m]->discrete[s], posed[k]->relative);
            for (int field = 0; field < 7; ++field) c.value[s][field].push_back(float(f[field]));
        }
    }
    return r;
}

// The Rel thresholds as cosines, of the angle (axes) and of the half angle (quaternions), and
// squared distances in mm.
struct RelLimits {
    std::array<float, 3> cos_axis, cos_half, max_mm2;
};

RelLimits rel_limits() {
    RelLimits l;
    for (std::size_t r = 0; r < kRel.size(); ++r) {
        const double rad = kRel[r][0] * M_PI / 180;
        l.cos_axis[r] = float(std::cos(rad));
        l.cos_half[r] = float(std::cos(rad / 2));
        l.max_mm2[r] = float((10 * kRel[r][1]) * (10 * kRel[r][1]));
    }
    return l;
}

// How many of one model's candidates are within each Rel threshold of the reference feature
// `ref` (a candidate that is the reference itself counts too). `best` and `dist2` are scratch.
std::array<int, 3> count_within(const Candidates& c, const Feature& ref, const RelLimits& limits,
                                std::vector<float>* best, std::vector<float>* dist2) {
    std::array<float, 7> f;
    for (int field = 0; field < 7; ++field) f[field] = float(ref[field]);
    const std::size_t nk = c.instance.size();
    best->assign(nk, -2.0f);
    dist2->assign(nk, 0.0f);
    // The copy closest in rotation; its translation distance.
    for (std::size_t s = 0; s < c.value.size(); ++s) {
        const auto& v = c.value[s];
        for (std::size_t k = 0; k < nk; ++k) {
            float cosine, d2;
            if (c.continuous) {
                cosine = f[0] * v[0][k] + f[1] * v[1][k] + f[2] * v[2][k];
                const float dh = f[3] - v[3][k], dr = f[4] - v[4][k];
                d2 = dh * dh + dr * dr;
            } else {
                cosine =
                    std::abs(f[0] * v[0][k] + f[1] * v[1][k] + f[2] * v[2][k] + f[3] * v[3][k]);
                const float dx = f[4] - v[4][k], dy = f[5] - v[5][k], dz = f[6] - v[6][k];
                d2 = dx * dx + dy * dy + dz * dz;
            }
            const bool better = cosine > (*best)[k];
            (*best)[k] = better ? cosine : (*best)[k];
            (*dist2)[k] = better ? d2 : (*dist2)[k];
        }
    }
    const auto& cos_limit = c.continuous ? limits.cos_axis : limits.cos_half;
    std::array<int, 3> here{0, 0, 0};
    for (std::size_t k = 0; k < nk; ++k)
        for (std::size_t r = 0; r < kRel.size(); ++r)
            here[r] += (*best)[k] >= cos_limit[r] && (*dist2)[k] <= limits.max_mm2[r];
    return here;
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
    const RelativeFeatures features = relative_features(posed, symmetries);
    const RelLimits limits = rel_limits();
    std::vector<std::array<int, 3>> counts(posed.size(), {0, 0, 0});
    tbb::parallel_for(std::size_t(0), posed.size(), [&](std::size_t j) {
        std::vector<float> best, dist2;
        const int own_model = features.model_of_obj.at(posed[j]->obj_id);
        for (std::size_t m = 0; m < features.models.size(); ++m) {
            std::array<int, 3> here = count_within(features.candidates[m], features.reference[m][j],
                                                   limits, &best, &dist2);
            // j itself is among the candidates of its own model, at distance 0.
            if (int(m) == own_model)
                for (std::size_t r = 0; r < kRel.size(); ++r) here[r] -= 1;
            for (std::size_t r = 0; r < kRel.size(); ++r) counts[j][r] += here[r];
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
