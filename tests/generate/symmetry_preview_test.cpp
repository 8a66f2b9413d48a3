// The symmetry preview on real meshes: a true symmetry leaves the pictures unchanged up to
// sampling noise and a false one does not, the texture counts, the views show the object, the
// axes land where the camera projects them, the PNG bytes decode to the same pixels, and the
// bytes do not depend on the thread count.
#include "ov9d/generate/symmetry_preview.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ov9d/core/error.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/render/color.h"

namespace ov9d {
namespace {

// Small and few samples: the tests check agreement, not beauty.
PreviewSettings test_settings() {
    PreviewSettings s;
    s.size = 96;
    s.spp = 4;
    return s;
}

Model load(const std::string& name) {
    return load_model(std::string(OV9D_TEST_DATA) + "/meshes/" + name);
}

// Rotation by angle about axis through the bbox centre c: t = c − R c.
RigidTransform rotation_about_centre(const Model& model, const Vec3& axis, double angle_deg) {
    const Vec3 c = model.info.bbox_min_mm + model.info.bbox_size_mm / 2;
    RigidTransform T;
    T.R = axis_angle(axis, angle_deg * M_PI / 180);
    T.t = c - T.R * c;
    return T;
}

double max_of(const std::vector<double>& v) {
    return *std::max_element(v.begin(), v.end());
}
double min_of(const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
}

// Decodes PNG bytes through OpenImageIO's reader, not the code under test.
Rgb8Image decode_png(const std::string& bytes) {
    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create("png");
    EXPECT_TRUE(in && in->set_ioproxy(&memory));
    OIIO::ImageSpec spec;
    EXPECT_TRUE(in->open("memory.png", spec)) << in->geterror();
    Rgb8Image image{spec.width, spec.height, spec.nchannels, {}};
    image.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(
        in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, image.pixels.data()));
    in->close();
    return image;
}

std::array<std::uint8_t, 3> pixel(const Rgb8Image& image, const Vec2& uv) {
    const int x = int(std::floor(uv.x())), y = int(std::floor(uv.y()));
    return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

class SymmetryPreview : public ::testing::Test {
  protected:
    EmbreeDevice device;
};

// The cylinder's 416 triangles map onto one another under a half turn about z (and the flips
// about x and y), and view k's pixel samples are the same whatever stands in front of the camera,
// so the rotated pictures equal the originals but for float rounding in the moved instance (its
// R holds sin π ≈ 1e-16), which could flip a sample only where it grazes an edge. Measured: 0 in
// every view, byte for byte. One flipped sample moves a view's mean by at most 1 / (spp · object
// pixels) ≈ 3e-4 here (≈ 900 object pixels at 96², 4 spp), so 1e-3 allows a few such flips and no
// visible change. The teapot's spout and handle trade places: 0.062–0.111 measured.
TEST_F(SymmetryPreview, HalfTurnsOfTheCylinderChangeNothingButTheTeapotDiffers) {
    const Model cylinder = load("cylinder.stl");
    const Model teapot = load("teapot.stl");
    for (const Vec3& axis : std::vector<Vec3>{Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY()}) {
        const SymmetryComparison cyl = compare_symmetry(
            device, cylinder, rotation_about_centre(cylinder, axis, 180), test_settings());
        ASSERT_EQ(cyl.mean_difference.size(), 4u);
        EXPECT_LT(max_of(cyl.mean_difference), 1e-3) << axis.transpose();
    }
    const SymmetryComparison cyl = compare_symmetry(
        device, cylinder, rotation_about_centre(cylinder, Vec3::UnitZ(), 180), test_settings());
    const SymmetryComparison tea = compare_symmetry(
        device, teapot, rotation_about_centre(teapot, Vec3::UnitZ(), 180), test_settings());
    ASSERT_EQ(tea.mean_difference.size(), 4u);
    EXPECT_GT(min_of(tea.mean_difference), 0.03);
    EXPECT_GT(min_of(tea.mean_difference), 30 * std::max(max_of(cyl.mean_difference), 1e-3));
    // An angle the facets do not repeat at: the shape holds but the flat-shaded facets move,
    // which the pictures show faintly (0.006–0.008 measured), still well below the teapot.
    const SymmetryComparison odd = compare_symmetry(
        device, cylinder, rotation_about_centre(cylinder, Vec3::UnitZ(), 37), test_settings());
    EXPECT_LT(max_of(odd.mean_difference), 0.015);
    EXPECT_GT(min_of(tea.mean_difference), 4 * max_of(odd.mean_difference));
    // The heat map shows it: the teapot's has bright pixels, the cylinder's none.
    for (int v = 0; v < 4; ++v) {
        EXPECT_EQ(
            *std::max_element(cyl.difference[v].pixels.begin(), cyl.difference[v].pixels.end()), 0);
        EXPECT_EQ(
            *std::max_element(tea.difference[v].pixels.begin(), tea.difference[v].pixels.end()),
            255);
    }
}

// Geometrically a quarter turn about z maps the cube onto itself; its texture does not.
// Measured 0.089–0.094.
TEST_F(SymmetryPreview, TextureBreaksTheCubesQuarterTurnAndIdentityIsExact) {
    const Model box = load("BoxTextured.glb");
    const SymmetryComparison same =
        compare_symmetry(device, box, RigidTransform::identity(), test_settings());
    const SymmetryComparison quarter = compare_symmetry(
        device, box, rotation_about_centre(box, Vec3::UnitZ(), 90), test_settings());
    for (int v = 0; v < 4; ++v) {
        EXPECT_EQ(same.mean_difference[v], 0.0);
        EXPECT_EQ(same.original[v].pixels, same.rotated[v].pixels);
        for (std::uint8_t b : same.difference[v].pixels) ASSERT_EQ(b, 0);
        EXPECT_GT(quarter.mean_difference[v], 0.04);
        EXPECT_EQ(quarter.original[v].pixels, same.original[v].pixels);
    }
}

// The duck seen from 2.5 diagonals covers 10–13 % of the picture (measured); the sky shows
// elsewhere, so the pixels that are not sky agree with the renderer's own coverage.
TEST_F(SymmetryPreview, ViewsShowTheObjectAtTheRequestedSize) {
    const Model duck = load("Duck.glb");
    const std::vector<PreviewView> views = render_object_views(device, duck, {}, test_settings());
    ASSERT_EQ(views.size(), 4u);
    const std::uint8_t sky = encode_srgb8(0.3f);  // the sky's radiance, as 8-bit sRGB
    for (const PreviewView& view : views) {
        EXPECT_EQ(view.image.width, 96);
        EXPECT_EQ(view.image.height, 96);
        EXPECT_EQ(view.image.channels, 3);
        ASSERT_EQ(view.image.pixels.size(), 96u * 96u * 3u);
        EXPECT_EQ(view.image.at(0, 0, 0), sky);
        int not_sky = 0;
        for (size_t p = 0; p < view.image.pixels.size(); p += 3)
            not_sky += view.image.pixels[p] != sky || view.image.pixels[p + 1] != sky ||
                       view.image.pixels[p + 2] != sky;
        EXPECT_GT(view.coverage, 0.08);
        EXPECT_LT(view.coverage, 0.2);
        // Edge pixels whose centre misses the duck still show some of it.
        EXPECT_NEAR(not_sky / (96.0 * 96.0), view.coverage, 0.02);
    }
    // The four views are of four sides: no two alike.
    for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) EXPECT_NE(views[a].image.pixels, views[b].image.pixels);
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

Vec2 floor2(const Vec2& uv) {
    return {std::floor(uv.x()), std::floor(uv.y())};
}

// Two axes through the centre, along y and x: both ends of each take its colour, and every
// pixel the drawing changes lies on a line between the projected ends or by a label, which sits
// one font size (10 px at this size) beyond the + end.
TEST_F(SymmetryPreview, AnAxisIsDrawnWhereTheCameraProjectsIt) {
    const Model teapot = load("teapot.stl");
    const std::vector<PreviewAxis> axes = {{Vec3::UnitY(), Vec3::Zero()},
                                           {2 * Vec3::UnitX(), Vec3::Zero()}};
    const std::vector<PreviewView> plain = render_object_views(device, teapot, {}, test_settings());
    const std::vector<PreviewView> drawn =
        render_object_views(device, teapot, axes, test_settings());
    ASSERT_EQ(drawn.size(), 4u);
    const double half = 0.6 * teapot.info.diameter_mm;
    for (int v = 0; v < 4; ++v) {
        const Camera& camera = drawn[v].camera;
        std::vector<Vec2> minus, plus;
        for (const PreviewAxis& axis : axes) {
            const Vec3 d = axis.axis.normalized();
            minus.push_back(camera.project(camera.cam_from_world * (axis.offset - half * d)));
            plus.push_back(camera.project(camera.cam_from_world * (axis.offset + half * d)));
        }
        int changed = 0;
        for (int y = 0; y < 96; ++y)
            for (int x = 0; x < 96; ++x) {
                if (plain[v].image.at(x, y, 0) == drawn[v].image.at(x, y, 0) &&
                    plain[v].image.at(x, y, 1) == drawn[v].image.at(x, y, 1) &&
                    plain[v].image.at(x, y, 2) == drawn[v].image.at(x, y, 2))
                    continue;
                ++changed;
                bool explained = false;
                for (size_t k = 0; k < axes.size(); ++k)
                    explained =
                        explained ||
                        distance_to_segment(Vec2(x, y), floor2(minus[k]), floor2(plus[k])) <= 1.0 ||
                        (Vec2(x, y) - plus[k]).norm() <= 25;
                EXPECT_TRUE(explained) << "view " << v << " pixel " << x << ", " << y;
            }
        for (size_t k = 0; k < axes.size(); ++k) {
            for (const Vec2& end : {minus[k], plus[k]}) {
                ASSERT_TRUE(end.x() >= 0 && end.x() < 96 && end.y() >= 0 && end.y() < 96);
                EXPECT_EQ(pixel(drawn[v].image, end), preview_axis_colour(int(k)))
                    << "view " << v << " axis " << k + 1;
            }
            // The line runs its whole projected length.
            EXPECT_GT(changed, (plus[k] - minus[k]).norm() * 0.9);
        }
        EXPECT_NE(preview_axis_colour(0), preview_axis_colour(1));
    }
}

TEST_F(SymmetryPreview, PngBytesDecodeToTheSamePixels) {
    const Model teapot = load("teapot.stl");
    const std::vector<PreviewView> views =
        render_object_views(device, teapot, {{Vec3::UnitZ(), Vec3::Zero()}}, test_settings());
    std::vector<Rgb8Image> images;
    for (const PreviewView& view : views) images.push_back(view.image);
    const Rgb8Image row = side_by_side(images);
    for (const Rgb8Image* image : {&views[0].image, &row}) {
        const std::string bytes = encode_png(*image);
        ASSERT_GT(bytes.size(), 8u);
        EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
        const Rgb8Image back = decode_png(bytes);
        EXPECT_EQ(back.width, image->width);
        EXPECT_EQ(back.height, image->height);
        EXPECT_EQ(back.channels, 3);
        EXPECT_EQ(back.pixels, image->pixels);
    }
}

TEST(SideBySide, PlacesImagesInOneRowWithGaps) {
    const Rgb8Image a{2, 3, 3, std::vector<std::uint8_t>(2 * 3 * 3, 200)};
    Rgb8Image b{4, 1, 3, std::vector<std::uint8_t>(4 * 1 * 3, 0)};
    b.at(3, 0, 2) = 77;
    const Rgb8Image row = side_by_side({a, b});
    EXPECT_EQ(row.width, 2 + 2 + 4);
    EXPECT_EQ(row.height, 3);
    EXPECT_EQ(row.at(1, 2, 0), 200);
    EXPECT_EQ(row.at(2, 0, 0), 24);  // the gap
    EXPECT_EQ(row.at(4, 0, 0), 0);
    EXPECT_EQ(row.at(7, 0, 2), 77);
    EXPECT_EQ(row.at(4, 1, 0), 24);  // below the shorter image
    EXPECT_THROW(side_by_side({}), Error);
}

TEST(DifferenceImage, IsBlackWhereEqualAndSaturatesAtAQuarterOfTheRange) {
    const Rgb8Image a{3, 1, 3, {10, 10, 10, 10, 10, 10, 0, 0, 0}};
    const Rgb8Image b{3, 1, 3, {10, 10, 10, 20, 20, 20, 255, 255, 255}};
    const Rgb8Image d = difference_image(a, b);
    EXPECT_EQ(d.at(0, 0, 0) + d.at(0, 0, 1) + d.at(0, 0, 2), 0);
    // s = 30 → t = 4 · 30 / 765 = 0.157: red at 3t = 0.47 of full, no green.
    EXPECT_EQ(d.at(1, 0, 0), 120);
    EXPECT_EQ(d.at(1, 0, 1), 0);
    EXPECT_EQ(d.at(2, 0, 0), 255);
    EXPECT_EQ(d.at(2, 0, 2), 255);
    EXPECT_DOUBLE_EQ(mean_difference(a, b), (30.0 + 765.0) / (3 * 765.0));
    EXPECT_DOUBLE_EQ(mean_difference(a, b, {0, 1, 0}), 30.0 / 765.0);
    EXPECT_EQ(mean_difference(a, b, {0, 0, 0}), 0.0);
    EXPECT_THROW(difference_image(a, Rgb8Image{1, 1, 3, {0, 0, 0}}), Error);
}

// Same inputs, same bytes, whether oneTBB runs one thread or all of them.
TEST_F(SymmetryPreview, SameBytesWhateverTheThreadCount) {
    const Model duck = load("Duck.glb");
    const std::vector<PreviewAxis> axes = {{Vec3::UnitY(), Vec3::Zero()}};
    const RigidTransform T = rotation_about_centre(duck, Vec3::UnitY(), 90);
    auto bytes = [&] {
        std::string all;
        for (const PreviewView& view : render_object_views(device, duck, axes, test_settings()))
            all += encode_png(view.image);
        const SymmetryComparison c = compare_symmetry(device, duck, T, test_settings());
        all += encode_png(side_by_side(c.rotated)) + encode_png(side_by_side(c.difference));
        for (double m : c.mean_difference) all += std::to_string(m);
        return all;
    };
    const std::string parallel = bytes();
    std::string serial;
    {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        serial = bytes();
    }
    EXPECT_EQ(parallel, serial);
    EXPECT_EQ(parallel, bytes());
}

TEST_F(SymmetryPreview, RefusesBadSettingsAndTransforms) {
    const Model cylinder = load("cylinder.stl");
    PreviewSettings s = test_settings();
    s.views = 0;
    EXPECT_THROW(preview_cameras(cylinder.info, s), Error);
    s = test_settings();
    s.distance_diagonals = 0.4;  // inside the bounding sphere
    EXPECT_THROW(compare_symmetry(device, cylinder, RigidTransform::identity(), s), Error);
    RigidTransform scaled;
    scaled.R *= 2;
    EXPECT_THROW(compare_symmetry(device, cylinder, scaled, test_settings()), Error);
    EXPECT_THROW(
        render_object_views(device, cylinder, {{Vec3::Zero(), Vec3::Zero()}}, test_settings()),
        Error);
}

// The cameras: on a circle of 2.5 diagonals about the centre at 30° elevation, 90° apart from
// 20°, each looking at the centre (it projects to the image centre).
TEST(PreviewCameras, StandWhereTheSettingsSay) {
    ObjectInfo info;
    info.bbox_min_mm = Vec3(-3, -4, -12);
    info.bbox_size_mm = Vec3(6, 8, 24);  // diagonal 26
    const std::vector<Camera> cameras = preview_cameras(info, PreviewSettings{});
    ASSERT_EQ(cameras.size(), 4u);
    for (int k = 0; k < 4; ++k) {
        const Camera& c = cameras[k];
        EXPECT_EQ(c.width, 256);
        EXPECT_EQ(c.height, 256);
        EXPECT_DOUBLE_EQ(c.fx(), c.fy());
        const Vec3 eye = c.cam_from_world.inverse().t;
        EXPECT_NEAR(eye.norm(), 2.5 * 26, 1e-9);
        EXPECT_NEAR(std::asin(eye.y() / eye.norm()) * 180 / M_PI, 30, 1e-9);
        // Azimuth about +y from +x, counter-clockwise seen from above: towards −z.
        const double azimuth = std::atan2(-eye.z(), eye.x()) * 180 / M_PI;
        EXPECT_NEAR(std::remainder(azimuth - (20 + 90 * k), 360), 0, 1e-9);
        const Vec2 centre = c.project(c.cam_from_world * Vec3::Zero());
        EXPECT_NEAR(centre.x(), 128, 1e-9);
        EXPECT_NEAR(centre.y(), 128, 1e-9);
        // +y points up in the image.
        EXPECT_LT(c.project(c.cam_from_world * Vec3(0, 5, 0)).y(), 128);
    }
}

}  // namespace
}  // namespace ov9d
