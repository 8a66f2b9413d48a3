// Reviews applied to annotations: accept and reject keep the symmetries and stamp the verdict,
// an edit turns axes into BOP's lists, and a body that is not exactly a review is refused with
// the reason.
#include "ov9d/symmetry/annotation_review.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

SymmetryAnnotation proposed_can() {
    SymmetryAnnotation a;
    a.name = "can_001";
    a.status = AnnotationStatus::Proposed;
    a.revision = 4;
    a.symmetries_continuous.push_back({Vec3::UnitZ(), Vec3(0, 0, 2)});
    ProposalRecord p;
    p.axes.push_back({Vec3::UnitZ(), Vec3(0, 0, 2), 0, 0, 0, 0, false, false});
    a.proposal = p;
    return a;
}

SymmetryAnnotation review(const char* body) {
    return apply_review(proposed_can(), Json::parse(body), "request", "2026-12-17T02:00:00Z");
}

void expect_refused(const char* body, const std::string& expected) {
    SCOPED_TRACE(body);
    try {
        review(body);
        ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "request");
        EXPECT_NE(e.reason().find(expected), std::string::npos) << e.reason();
    }
}

TEST(AnnotationReview, AcceptAndRejectStampTheVerdictAndTheNextRevision) {
    const SymmetryAnnotation accepted = review(R"({"action": "accept", "by": "ana"})");
    EXPECT_EQ(accepted.status, AnnotationStatus::Accepted);
    EXPECT_EQ(accepted.status_by, "ana");
    EXPECT_EQ(accepted.status_at, "2026-12-17T02:00:00Z");
    EXPECT_EQ(accepted.revision, 5);
    EXPECT_EQ(accepted.symmetries_continuous.size(), 1u);
    const SymmetryAnnotation rejected = review(R"({"action": "reject", "note": "a handle"})");
    EXPECT_EQ(rejected.status, AnnotationStatus::Rejected);
    EXPECT_EQ(rejected.status_by, "reviewer");
    EXPECT_EQ(rejected.note, "a handle");
}

TEST(AnnotationReview, AnEditOfAContinuousAxisWithAFlip) {
    const SymmetryAnnotation e = review(
        R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 2], "order": 0, "flip": true}]}})");
    EXPECT_EQ(e.status, AnnotationStatus::Edited);
    ASSERT_EQ(e.symmetries_continuous.size(), 1u);
    EXPECT_EQ(e.symmetries_continuous[0].axis, Vec3::UnitZ());
    EXPECT_EQ(e.symmetries_continuous[0].offset, Vec3(0, 0, 2));  // the proposal's centroid
    ASSERT_EQ(e.symmetries_discrete.size(), 1u);
    // The flip about x through the centroid: it maps the centroid onto itself.
    const RigidTransform& flip = e.symmetries_discrete[0];
    EXPECT_EQ(flip.R, Vec3(1, -1, -1).asDiagonal().toDenseMatrix());
    EXPECT_LT((flip * Vec3(0, 0, 2) - Vec3(0, 0, 2)).norm(), 1e-12);
}

TEST(AnnotationReview, APerpendicularTwoFoldAxisIsTheContinuousAxisFlip) {
    const SymmetryAnnotation e = review(
        R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 0}, {"axis": [0, 1, 0], "order": 2}]}})");
    ASSERT_EQ(e.symmetries_continuous.size(), 1u);
    ASSERT_EQ(e.symmetries_discrete.size(), 1u);
    EXPECT_NEAR(rotation_angle(e.symmetries_discrete[0].R), M_PI, 1e-12);
}

TEST(AnnotationReview, AnEditStartsFromTheCurrentSymmetriesAndKeepsTheirAxisPoint) {
    // The can as edited before: continuous about z through (0, 0, 2) with a flip.
    const SymmetryAnnotation edited = review(
        R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 0, "flip": true}]}})");
    const std::vector<ReviewAxis> axes = review_axes_of(edited);
    ASSERT_EQ(axes.size(), 1u);
    EXPECT_EQ(axes[0].order, 0);
    EXPECT_TRUE(axes[0].flip);
    // A square prism's group reads back as its 4-fold axis and its 2-fold ones.
    const SymmetryAnnotation prism = review(
        R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 4}, {"axis": [1, 0, 0], "order": 2}]}})");
    const std::vector<ReviewAxis> prism_axes = review_axes_of(prism);
    ASSERT_EQ(prism_axes.size(), 5u);  // z (4-fold), and four 2-fold axes in the xy plane
    EXPECT_EQ(prism_axes[0].order, 4);
    EXPECT_NEAR(std::abs(prism_axes[0].axis.z()), 1, 1e-9);
    // Editing it again keeps the axes through (0, 0, 2), where the symmetries already pass.
    const SymmetryAnnotation again = apply_review(
        prism,
        Json::parse(R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 2}]}})"),
        "request", "2026-12-17T02:00:00Z");
    ASSERT_EQ(again.symmetries_discrete.size(), 1u);
    EXPECT_LT((again.symmetries_discrete[0] * Vec3(0, 0, 2) - Vec3(0, 0, 2)).norm(), 1e-9);
}

TEST(AnnotationReview, AnEditOfDiscreteAxesListsTheirGroup) {
    // A square prism: 4-fold about z and a flip about x generate the 8 rotations of D4.
    const SymmetryAnnotation e = review(
        R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 4}, {"axis": [1, 0, 0], "order": 2}], "approximate": true}})");
    EXPECT_EQ(e.symmetries_discrete.size(), 7u);
    EXPECT_TRUE(e.symmetries_continuous.empty());
    EXPECT_TRUE(e.approximate);
    EXPECT_EQ(e.symmetry_class(), SymmetryClass::Discrete);
    // Two continuous axes: every rotation, listed as the model's three axes.
    const SymmetryAnnotation sphere = review(
        R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 0}, {"axis": [1, 0, 0], "order": 0}]}})");
    EXPECT_EQ(sphere.symmetries_continuous.size(), 3u);
}

TEST(AnnotationReview, RefusesWhatIsNotAReview) {
    expect_refused(R"({"action": "delete"})", "'delete', expected accept, reject or edit");
    expect_refused(R"({"by": "ana"})", "action");
    expect_refused(R"({"action": "accept", "status": "accepted"})", "status");
    expect_refused(R"({"action": "accept", "by": ""})", "1 to 100 characters");
    expect_refused(R"({"action": "edit"})", "edit");
    expect_refused(R"({"action": "edit", "edit": {"axes": []}})", "is empty");
    expect_refused(R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 0], "order": 2}]}})",
                   "is zero");
    expect_refused(R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 13}]}})",
                   "expected 0 (continuous) or 2 to 12");
    expect_refused(
        R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 2, "flip": true}]}})",
        "continuous axis (order 0) only");
    expect_refused(R"({"action": "accept", "edit": {"axes": []}})", "action 'edit' only");
    // A 5-fold and a 4-fold axis at right angles generate no finite group.
    expect_refused(
        R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 5}, {"axis": [1, 0, 0], "order": 4}]}})",
        "not the axes of one finite group");
    expect_refused(R"([1, 2])", "is an array, expected an object");
    // Beside a continuous axis only its flip may stand.
    expect_refused(
        R"({"action": "edit", "edit": {"axes": [{"axis": [0, 0, 1], "order": 0}, {"axis": [1, 0, 0], "order": 4}]}})",
        "a 4-fold axis beside a continuous one");
}

}  // namespace
}  // namespace ov9d
