// Exactness of the ground-truth passes against analytic geometry.
#include "ov9d/render/gt_passes.h"

#include <gtest/gtest.h>

#include "ov9d/core/error.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "ov9d/render/shape_bvh.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

using test::ray_sphere;
using test::small_camera;

TEST(GtPasses, SphereDepthIsAnalyticTo1e3mm) {
    EmbreeDevice device;
    const double r = 60.0;
    const Vec3 centre(25.0, -15.0, 700.0);
    ShapeBvh sphere(device, r, Material{});
    FrameScene scene(device, {{&sphere, {Mat3::Identity(), centre}, false}});
    const Camera cam = small_camera();
    GtImages gt = render_gt(scene, cam);

    int hits = 0;
    double max_err = 0;
    for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x) {
            const Vec3 dir = camera_ray_dir(cam, x + 0.5, y + 0.5);
            const double t = ray_sphere(Vec3::Zero(), dir, centre, r);
            const size_t p = gt.pixel(x, y);
            if (t < 0) {
                // Misses by the analytic test must miss (or graze within float precision).
                if (gt.depth_mm[p] > 0) {
                    const double closest =
                        (centre - dir.normalized() * dir.normalized().dot(centre)).norm();
                    EXPECT_NEAR(closest, r, 1e-3) << x << "," << y;
                }
                continue;
            }
            ASSERT_GT(gt.depth_mm[p], 0) << x << "," << y;
            ++hits;
            max_err = std::max(max_err, std::abs(gt.depth_mm[p] - t * dir.z()));
        }
    EXPECT_GT(hits, 1000);
    EXPECT_LT(max_err, 1e-3);
}

TEST(GtPasses, TiltedPlaneDepthIsAnalyticTo1e3mm) {
    EmbreeDevice device;
    Mesh plane = test::square_mesh(4000.0);
    ShapeBvh shape(device, plane);
    // Tilted 35° about x and 20° about y, 900 mm in front.
    const Mat3 R =
        axis_angle(Vec3::UnitX(), 35 * M_PI / 180) * axis_angle(Vec3::UnitY(), 20 * M_PI / 180);
    const Vec3 t(40, -30, 900);
    FrameScene scene(device, {{&shape, {R, t}, false}});
    const Camera cam = small_camera();
    GtImages gt = render_gt(scene, cam);
    const Vec3 n = R.col(2);
    double max_err = 0;
    for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x) {
            const Vec3 dir = camera_ray_dir(cam, x + 0.5, y + 0.5);
            const double z = n.dot(t) / n.dot(dir);  // ray–plane, dir.z = 1
            const size_t p = gt.pixel(x, y);
            ASSERT_GT(gt.depth_mm[p], 0);
            max_err = std::max(max_err, std::abs(gt.depth_mm[p] - z));
            // Normal in the camera frame faces the camera.
            EXPECT_NEAR(std::abs(gt.normal_cam[p].cast<double>().dot(n)), 1.0, 1e-5);
            EXPECT_LT(gt.normal_cam[p].cast<double>().dot(dir), 0);
        }
    EXPECT_LT(max_err, 1e-3);
}

TEST(GtPasses, NocsIsTheNocsOfTheBackProjectedDepthPoint) {
    EmbreeDevice device;
    const double r = 50.0;
    ShapeBvh sphere(device, r, Material{});
    const RigidTransform cam_from_model{axis_angle(Vec3(1, 2, 3), 0.8), Vec3(-10, 5, 600)};
    FrameScene scene(device, {{&sphere, cam_from_model, false}});
    const Camera cam = small_camera();
    GtImages gt = render_gt(scene, cam);
    const double diag = 2 * r * std::sqrt(3.0);
    int checked = 0;
    for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x) {
            const size_t p = gt.pixel(x, y);
            if (gt.gt_index[p] != 0) continue;
            const Vec3 p_cam = cam.back_project(Vec2(x + 0.5, y + 0.5), gt.depth_mm[p]);
            const Vec3 nocs = cam_from_model.inverse() * p_cam / diag + Vec3::Constant(0.5);
            EXPECT_NEAR((gt.nocs[p].cast<double>() - nocs).norm(), 0, 1e-6);
            ++checked;
        }
    EXPECT_GT(checked, 500);
}

TEST(GtPasses, MasksAndCountsOfOverlappingSpheresMatchTheAnalyticDiscs) {
    EmbreeDevice device;
    ShapeBvh front(device, 40.0, Material{}), back(device, 70.0, Material{});
    const Vec3 c_front(-10, 0, 500), c_back(30, 10, 800);
    // Scenery (a wall behind) occludes nothing in front and has no mask.
    Mesh wall = test::square_mesh(5000);
    ShapeBvh wall_shape(device, wall);
    FrameScene scene(device, {{&front, {Mat3::Identity(), c_front}, false},
                              {&wall_shape, {Mat3::Identity(), Vec3(0, 0, 2000)}, true},
                              {&back, {Mat3::Identity(), c_back}, false}});
    const Camera cam = small_camera();
    GtImages gt = render_gt(scene, cam);
    ASSERT_EQ(gt.objects.size(), 2u);
    const ObjectGt& f = gt.objects[0];
    const ObjectGt& b = gt.objects[1];
    int occluded = 0, amodal_back = 0;
    for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x) {
            const size_t p = gt.pixel(x, y);
            const Vec3 dir = camera_ray_dir(cam, x + 0.5, y + 0.5);
            const bool in_front = ray_sphere(Vec3::Zero(), dir, c_front, 40.0) > 0;
            const bool in_back = ray_sphere(Vec3::Zero(), dir, c_back, 70.0) > 0;
            EXPECT_EQ(f.amodal[p], in_front) << x << "," << y;
            EXPECT_EQ(b.amodal[p], in_back) << x << "," << y;
            // Visible masks are exactly "gt index == i".
            EXPECT_EQ(f.visible[p], gt.gt_index[p] == 0);
            EXPECT_EQ(b.visible[p], gt.gt_index[p] == 1);
            EXPECT_EQ(b.visible[p], in_back && !in_front);
            if (in_back && in_front) ++occluded;
            amodal_back += in_back;
            // The wall fills the rest: depth everywhere, no object.
            EXPECT_GT(gt.depth_mm[p], 0);
        }
    EXPECT_GT(occluded, 50);
    EXPECT_EQ(b.px_count_all, amodal_back);  // fully inside the image
    EXPECT_EQ(b.px_count_visib, amodal_back - occluded);
    EXPECT_NEAR(b.visib_fract, double(amodal_back - occluded) / amodal_back, 1e-12);
    EXPECT_EQ(b.px_count_valid, amodal_back);
}

TEST(GtPasses, PxCountAllCountsPastTheImageBorderLikeBopToolkit) {
    EmbreeDevice device;
    const double r = 80.0;
    const Camera cam = small_camera();
    // Centre projects left of the image: most of the disc is outside.
    const Vec3 centre(-260.0, 0.0, 700.0);
    ShapeBvh sphere(device, r, Material{});
    FrameScene scene(device, {{&sphere, {Mat3::Identity(), centre}, false}});
    GtImages gt = render_gt(scene, cam);
    int all = 0, inside = 0, x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);
    for (int y = -cam.height; y < 2 * cam.height; ++y)
        for (int x = -cam.width; x < 2 * cam.width; ++x) {
            if (ray_sphere(Vec3::Zero(), camera_ray_dir(cam, x + 0.5, y + 0.5), centre, r) < 0)
                continue;
            ++all;
            x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
            if (x >= 0 && y >= 0 && x < cam.width && y < cam.height) ++inside;
        }
    const ObjectGt& o = gt.objects[0];
    ASSERT_GT(inside, 0);
    EXPECT_GT(all, 2 * inside);
    EXPECT_EQ(o.px_count_all, all);
    EXPECT_EQ(o.px_count_visib, inside);
    EXPECT_EQ(o.bbox_obj, (std::array<int, 4>{x0, y0, x1 - x0, y1 - y0}));
    EXPECT_LT(o.bbox_obj[0], 0);  // the amodal box reaches past the border, as in BOP
    EXPECT_EQ(o.bbox_visib[0], 0);
}

TEST(GtPasses, MoreThanThirtyObjectsKeepTheirOwnAmodalMasks) {
    EmbreeDevice device;
    ShapeBvh sphere(device, 12.0, Material{});
    std::vector<RenderInstance> instances;
    // 35 spheres in a row, each half hidden behind the previous one (same mask bits for 0 and 30).
    for (int i = 0; i < 35; ++i)
        instances.push_back(
            {&sphere, {Mat3::Identity(), Vec3(-170 + 10.0 * i, 0, 600 + 30.0 * i)}, false});
    FrameScene scene(device, instances);
    const Camera cam = small_camera(320, 120);
    GtImages gt = render_gt(scene, cam);
    ASSERT_EQ(gt.objects.size(), 35u);
    for (int g : {0, 30, 31, 34}) {
        const Vec3 c = instances[g].cam_from_model.t;
        for (int y = 0; y < cam.height; ++y)
            for (int x = 0; x < cam.width; ++x) {
                const bool in =
                    ray_sphere(Vec3::Zero(), camera_ray_dir(cam, x + 0.5, y + 0.5), c, 12.0) > 0;
                ASSERT_EQ(gt.objects[g].amodal[gt.pixel(x, y)], in) << g << " " << x << "," << y;
            }
    }
}

TEST(GtPasses, RejectsBadCamerasAndTransforms) {
    EmbreeDevice device;
    ShapeBvh sphere(device, 10.0, Material{});
    FrameScene scene(device, {{&sphere, {Mat3::Identity(), Vec3(0, 0, 100)}, false}});
    Camera cam = small_camera();
    cam.K(0, 0) = 0;
    EXPECT_THROW(render_gt(scene, cam), Error);
    RigidTransform bad{Mat3::Identity(), Vec3(0, 0, std::nan(""))};
    EXPECT_THROW(FrameScene(device, {{&sphere, bad, false}}), Error);
}

}  // namespace
}  // namespace ov9d
