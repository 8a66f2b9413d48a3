// The metrics on instances built in memory: predictions equal to the ground truth give 100%
// everywhere; one constant offset for a whole category gives Rel 100% and Abs 0%; thresholds
// and failures count as the docs say.
#include <gtest/gtest.h>

#include <cmath>

#include "ov9d/core/rng.h"
#include "ov9d/eval/eval_report.h"
#include "ov9d/eval/metrics.h"

namespace ov9d {
namespace {

struct Fixture {
    std::vector<EvalInstance> instances;
    std::map<int, SymmetryModel> symmetries;
};

// n instances of one 100×60×40 mm object, seen from various poses; pred = gt ∘ offset.
Fixture category(int n, const RigidTransform& offset, const std::string& name = "mug",
                 int obj_id = 1) {
    Fixture f;
    ObjectInfo info;
    info.bbox_min_mm = Vec3(-50, -30, -20);
    info.bbox_size_mm = Vec3(100, 60, 40);
    f.symmetries[obj_id] = symmetry_model(info);
    for (int i = 0; i < n; ++i) {
        EvalInstance e;
        e.scene = "s";
        e.im_id = i;
        e.obj_id = obj_id;
        e.category = name;
        const RigidTransform gt{axis_angle(Vec3(std::sin(i), 1, std::cos(2 * i)), 0.3 * i),
                                Vec3(10 * i, -5 * i, 600 + 7 * i)};
        e.gt = {gt.R, gt.t, info.bbox_size_mm};
        const RigidTransform pred = gt * offset;
        e.pred = {pred.R, pred.t, info.bbox_size_mm};
        e.posed = true;
        e.score = 1;
        f.instances.push_back(e);
    }
    compute_errors(&f.instances, f.symmetries, IouKind::Oriented, 1);
    return f;
}

std::vector<const EvalInstance*> pointers(const Fixture& f) {
    std::vector<const EvalInstance*> p;
    for (const EvalInstance& e : f.instances) p.push_back(&e);
    return p;
}

TEST(GroupMetrics, PerfectPredictionsScoreOneEverywhere) {
    const Fixture f = category(12, RigidTransform::identity());
    const GroupMetrics m = group_metrics(pointers(f), f.symmetries);
    EXPECT_EQ(m.instances, 12);
    for (int i = 0; i < kMetricCount; ++i) EXPECT_EQ(m.values[i], 1.0) << kMetricNames[i];
    EXPECT_NEAR(m.mean_iou, 1.0, 1e-9);
}

TEST(GroupMetrics, AConstantOffsetIsRelativelyPerfectAndAbsolutelyWrong) {
    // The estimator sees every object in a frame turned 30° about x and shifted 12 cm: the
    // category's frames agree with one another (Rel 100%), none with the annotation (Abs 0%).
    const RigidTransform offset{axis_angle(Vec3::UnitX(), M_PI / 6), Vec3(120, 0, 0)};
    const Fixture f = category(10, offset);
    const GroupMetrics m = group_metrics(pointers(f), f.symmetries);
    for (int i = 3; i < 7; ++i) EXPECT_EQ(m.values[i], 0.0) << kMetricNames[i];
    for (int i = 7; i < 10; ++i) EXPECT_EQ(m.values[i], 1.0) << kMetricNames[i];
    EXPECT_NEAR(m.mean_rotation_deg, 30, 1e-9);
    EXPECT_NEAR(m.mean_translation_cm, 12, 1e-9);
}

TEST(GroupMetrics, RelativeCountsTheLargestConsistentSubset) {
    // 6 of 9 instances share one offset, 3 have each another: max_j is 5 of the 8 others.
    Fixture f = category(9, RigidTransform{axis_angle(Vec3::UnitY(), 0.4), Vec3::Zero()});
    for (int i = 6; i < 9; ++i) {
        const RigidTransform gt = f.instances[i].gt.cam_from_model();
        const RigidTransform other{axis_angle(Vec3::UnitZ(), 0.5 * i), Vec3(0, 30.0 * i, 0)};
        const RigidTransform pred = gt * other;
        f.instances[i].pred.R = pred.R;
        f.instances[i].pred.t = pred.t;
    }
    compute_errors(&f.instances, f.symmetries, IouKind::Oriented, 1);
    const GroupMetrics m = group_metrics(pointers(f), f.symmetries);
    EXPECT_NEAR(m.values[7], 5.0 / 8.0, 1e-12);
}

TEST(GroupMetrics, FailedInstancesCountAsMissesAndThresholdsAreInclusive) {
    // 2 cm exactly along x passes 5°2cm; a failed instance passes nothing.
    Fixture f = category(4, RigidTransform{Mat3::Identity(), Vec3(20, 0, 0)});
    f.instances[3].posed = false;
    const GroupMetrics m = group_metrics(pointers(f), f.symmetries);
    EXPECT_EQ(m.posed, 3);
    EXPECT_DOUBLE_EQ(m.values[3], 0.75);         // 5°2cm
    EXPECT_NEAR(m.values[7], 2.0 / 3.0, 1e-12);  // Rel: the 2 others posed of 3
    const PrecisionCurves c = precision_curves(pointers(f));
    EXPECT_DOUBLE_EQ(c.translation_precision[20], 0.75);  // ≤ 2.0 cm
    EXPECT_DOUBLE_EQ(c.translation_precision[19], 0.0);   // ≤ 1.9 cm
}

TEST(BuildReport, TheMeanIsOverCategoriesAndClassesAreSplit) {
    Fixture a = category(4, RigidTransform::identity(), "mug", 1);
    Fixture b = category(4, RigidTransform{Mat3::Identity(), Vec3(300, 0, 0)}, "bowl", 2);
    EvalInput input;
    input.instances = a.instances;
    input.instances.insert(input.instances.end(), b.instances.begin(), b.instances.end());
    input.symmetries = a.symmetries;
    input.symmetries[2] = b.symmetries.at(2);
    const EvalReport r = build_report(input, IouKind::Oriented, 1);
    EXPECT_EQ(r.categories.size(), 2u);
    EXPECT_DOUBLE_EQ(r.categories.at("mug").values[1], 1.0);
    EXPECT_DOUBLE_EQ(r.categories.at("bowl").values[1], 0.0);
    EXPECT_DOUBLE_EQ(r.overall[1], 0.5);
    EXPECT_EQ(r.classes.size(), 1u);  // both non-symmetric
    const std::string md = report_markdown(r, "t");
    EXPECT_NE(md.find("| mug | 4 | 100.0 | 100.0 | 100.0 | 100.0 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| **mean** | 8 | 50.0 |"), std::string::npos) << md;
    const Json j = report_json(r);
    EXPECT_EQ(j["categories"]["bowl"]["IoU50"].get<double>(), 0.0);
    EXPECT_EQ(j["symmetry_classes"]["NS"]["mean"]["IoU50"].get<double>(), 0.5);
}

// The relative metric's fast path (features and dot products) against the plain definition,
// with symmetric_relative_distance over every pair, on noisy poses of a 2-fold and a
// continuous-symmetric object in one category.
TEST(GroupMetrics, RelativeAgreesWithThePlainDefinition) {
    ObjectInfo two_fold, turning;
    two_fold.bbox_min_mm = Vec3(-50, -30, -20);
    two_fold.bbox_size_mm = Vec3(100, 60, 40);
    two_fold.symmetries_discrete.push_back({axis_angle(Vec3::UnitY(), M_PI), Vec3::Zero()});
    turning.bbox_min_mm = Vec3(-30, -60, -30);
    turning.bbox_size_mm = Vec3(60, 120, 60);
    turning.symmetries_continuous.push_back({Vec3(0, 1, 0), Vec3::Zero()});
    std::map<int, SymmetryModel> symmetries = {{1, symmetry_model(two_fold)},
                                               {2, symmetry_model(turning)}};
    std::vector<EvalInstance> instances;
    Rng rng(8);
    // One draw a statement: a call's arguments have no evaluation order.
    const auto normal3 = [&rng] {
        const double x = rng.normal(), y = rng.normal(), z = rng.normal();
        return Vec3(x, y, z);
    };
    const auto turn = [&](double max_rad) {
        const Vec3 axis = normal3();
        return axis_angle(axis, max_rad * rng.uniform());
    };
    for (int i = 0; i < 60; ++i) {
        EvalInstance e;
        e.obj_id = 1 + i % 2;
        e.category = "c";
        e.posed = true;
        const RigidTransform gt{turn(3), Vec3(0, 0, 700)};
        // A common offset, noise of a few degrees and centimetres, some symmetric flips.
        const RigidTransform noise{turn(0.12), normal3() * 25};
        const RigidTransform flip{axis_angle(Vec3::UnitY(), i % 3 == 0 ? M_PI : 0.7 * i),
                                  Vec3::Zero()};
        const RigidTransform pred = gt * (e.obj_id == 2 || i % 3 == 0 ? flip : RigidTransform{}) *
                                    RigidTransform{axis_angle(Vec3::UnitX(), 0.3), Vec3(10, 0, 0)} *
                                    noise;
        e.gt = {gt.R, gt.t, Vec3(1, 1, 1)};
        e.pred = {pred.R, pred.t, Vec3(1, 1, 1)};
        instances.push_back(e);
    }
    compute_errors(&instances, symmetries, IouKind::Oriented, 1);
    std::vector<const EvalInstance*> group;
    for (const EvalInstance& e : instances) group.push_back(&e);
    const GroupMetrics m = group_metrics(group, symmetries, 1);
    const double thresholds[3][2] = {{5, 5}, {10, 5}, {10, 10}};
    for (int r = 0; r < 3; ++r) {
        int best = 0;
        for (std::size_t j = 0; j < group.size(); ++j) {
            int count = 0;
            for (std::size_t k = 0; k < group.size(); ++k) {
                if (k == j) continue;
                const PoseError d = symmetric_relative_distance(
                    symmetries.at(group[k]->obj_id), group[j]->relative, group[k]->relative);
                count +=
                    d.rotation_deg <= thresholds[r][0] && d.translation_mm <= 10 * thresholds[r][1];
            }
            best = std::max(best, count);
        }
        EXPECT_NEAR(m.values[7 + r], best / 59.0, 1e-12) << r;
        EXPECT_GT(best, 0);
    }
}

}  // namespace
}  // namespace ov9d
