// --compat nocs against NOCS_CVPR2019 utils.py's formulas: the values below were computed by
// tests/eval/nocs_reference.py (the formulas restated with numpy, Debian's python3-numpy) on
// the same inputs, not by ov9d.
#include <gtest/gtest.h>

#include <cmath>

#include "ov9d/eval/box_iou.h"
#include "ov9d/eval/nocs_compat.h"

namespace ov9d {
namespace {

// nocs_reference.py's inputs, in mm (it works in metres; IoU does not care, cm follow).
Pose9D gt_box() {
    return {axis_angle(Vec3(0.2, 1, 0.1), 0.7), Vec3(50, -20, 700), Vec3(120, 250, 120)};
}
Pose9D pred_box() {
    return {axis_angle(Vec3(0.25, 1, 0.0), 1.2), Vec3(70, -10, 720), Vec3(100, 220, 140)};
}

TEST(NocsCompat, Iou3dNewWithItsAxisZeroMinMax) {
    EXPECT_NEAR(nocs_compat_iou(pred_box(), gt_box(), false), 0.60784817533228686, 1e-12);
    EXPECT_NEAR(nocs_compat_iou(pred_box(), gt_box(), true), 0.62497868842395998, 1e-12);
    // Not the boxes' IoU: the exact one differs.
    EXPECT_GT(std::abs(box_iou(pred_box(), gt_box()) - 0.60784817533228686), 0.05);
}

TEST(NocsCompat, RtDegreeCmSymmetry) {
    const auto none = nocs_compat_rt_error(pred_box(), gt_box(), SymmetryClass::None);
    EXPECT_NEAR(none[0], 29.172269117920045, 1e-9);
    EXPECT_NEAR(none[1], 3.0000000000000018, 1e-12);
    const auto cs = nocs_compat_rt_error(pred_box(), gt_box(), SymmetryClass::Continuous);
    EXPECT_NEAR(cs[0], 10.738552003527445, 1e-9);
    const auto ds = nocs_compat_rt_error(pred_box(), gt_box(), SymmetryClass::Discrete);
    EXPECT_NEAR(ds[0], 29.172269117920045, 1e-9);
}

TEST(NocsCompat, ArccosIsNotClippedAsInNumpy) {
    // gt_box's rotation as a file with 6 decimals holds it: no longer exactly orthogonal, so
    // its singular values differ (by a few 1e-7) and, by the AM–GM inequality, ‖R‖²_F > 3·det(R)^⅔.
    // After utils.py's R / ∛det R, a rotation compared with itself has (tr R₁R₁ᵀ − 1)/2 =
    // 1 + 2e-13, a thousand ulps above 1 (not a rounding that may go either way): numpy's
    // arccos gives NaN, and NaN passes no threshold.
    Pose9D a = gt_box();
    a.R << 0.773801, -0.018077, 0.633171, 0.107661, 0.988802, -0.103342, -0.624213, 0.148134,
        0.767082;
    const Mat3 R1 = a.R / std::cbrt(a.R.determinant());
    ASSERT_GT(((R1 * R1.transpose()).trace() - 1) / 2, 1 + 1e-13);
    for (SymmetryClass symmetry : {SymmetryClass::None, SymmetryClass::Discrete}) {
        const auto e = nocs_compat_rt_error(a, a, symmetry);
        EXPECT_TRUE(std::isnan(e[0])) << e[0];
        EXPECT_EQ(e[1], 0.0);
    }
    // ov9d's own angle (atan2 of sine and cosine, not arccos) gives the same pair 0.
    EXPECT_NEAR(rotation_angle(a.R * a.R.transpose()), 0, 1e-9);
}

TEST(NocsCompat, VocApFromMatchesAndScores) {
    // pred_match [0, −1, 2, −1, 1], scores [0.9, 0.8, 0.7, 0.95, 0.5], 4 ground truths.
    EXPECT_NEAR(nocs_compat_voc_ap({true, false, true, false, true}, {0.9, 0.8, 0.7, 0.95, 0.5}, 4),
                0.44999999999999996, 1e-15);
}

}  // namespace
}  // namespace ov9d
