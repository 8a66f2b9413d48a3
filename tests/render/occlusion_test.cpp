// Occlusion between annotated objects, as multi-object scenes have it: a near object hiding the
// left half of a far one leaves the far one's visible mask its right half (visib_fract ≈ 0.5),
// its amodal mask whole, and never a pixel in both objects' visible masks.
#include <gtest/gtest.h>

#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/shape_bvh.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

TEST(Occlusion, ANearObjectHidingHalfOfAFarOneLeavesItHalfVisible) {
    EmbreeDevice device;
    // Far: a 100 mm square 1000 mm away. Near: 25 × 60 mm at 500 mm, covering x ∈ [−50, 0] mm
    // of the far one's plane (twice as near, so twice as large on the image) and more than its
    // height.
    const Mesh far_mesh = test::square_mesh(100);
    Mesh near_mesh = test::square_mesh(1);
    near_mesh.positions = {{-25, -30, 0}, {0, -30, 0}, {0, 30, 0}, {-25, 30, 0}};
    const ShapeBvh far_shape(device, far_mesh), near_shape(device, near_mesh);
    // The far square's centre on the optical axis: the split falls at the principal point.
    const FrameScene scene(device, {{&far_shape, {Mat3::Identity(), Vec3(0, 0, 1000)}, false},
                                    {&near_shape, {Mat3::Identity(), Vec3(0, 0, 500)}, false}});
    Camera cam = test::small_camera();
    cam.K(0, 2) = 80;  // cx on a pixel border, so exactly half the far square's columns hide
    const GtImages gt = render_gt(scene, cam);
    const ObjectGt& far = gt.objects[0];
    const ObjectGt& near = gt.objects[1];

    EXPECT_NEAR(far.visib_fract, 0.5, 0.02);
    EXPECT_GT(far.px_count_all, 500);  // ~27 × 27 pixels at this focal length
    EXPECT_EQ(near.visib_fract, 1.0);
    for (int y = 0; y < gt.height; ++y)
        for (int x = 0; x < gt.width; ++x) {
            const size_t p = gt.pixel(x, y);
            EXPECT_FALSE(far.visible[p] && near.visible[p]) << x << "," << y;
            // The far one is seen only right of the principal point, where the near one ends.
            if (far.visible[p]) {
                EXPECT_GE(x + 0.5, cam.cx()) << x;
            }
            if (far.amodal[p] && x + 0.5 < cam.cx()) {
                EXPECT_TRUE(near.visible[p]) << x << "," << y;
            }
            // Depth is the near object's wherever it is the visible one.
            if (near.visible[p]) {
                EXPECT_NEAR(gt.depth_mm[p], 500.0, 1e-3);
            }
            if (far.visible[p]) {
                EXPECT_NEAR(gt.depth_mm[p], 1000.0, 1e-3);
            }
        }
    // The amodal mask is whole: the far square's full projection, left half included.
    int amodal_left = 0;
    for (int y = 0; y < gt.height; ++y)
        for (int x = 0; x < gt.width; ++x)
            amodal_left += far.amodal[gt.pixel(x, y)] && x + 0.5 < cam.cx();
    EXPECT_NEAR(double(amodal_left) / far.px_count_all, 0.5, 0.02);
}

}  // namespace
}  // namespace ov9d
