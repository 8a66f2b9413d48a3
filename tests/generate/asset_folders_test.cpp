// The recipe's asset folders: which files count as images and in what order, background
// photographs decoded to linear RGB and scaled to cover the frame (the crop choosing which part
// shows), and lat-long environment maps aligned to up, turned about it and scaled.
#include "ov9d/generate/asset_folders.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "../io/io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

namespace fs = std::filesystem;
using io_test::put_file;
using io_test::TempDir;

template <typename T>
void write_with_oiio(const std::string& path, int w, int h, OIIO::TypeDesc type,
                     const std::vector<T>& pixels) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out) << OIIO::geterror();
    const OIIO::ImageSpec spec(w, h, 3, type);
    ASSERT_TRUE(out->open(path, spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(type, pixels.data())) << out->geterror();
    ASSERT_TRUE(out->close());
}

// 4×2, 8-bit sRGB: left half red, right half blue.
void write_red_blue_png(const std::string& path) {
    std::vector<std::uint8_t> px;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            const bool left = x < 2;
            px.insert(px.end(), {std::uint8_t(left ? 255 : 0), 0, std::uint8_t(left ? 0 : 255)});
        }
    write_with_oiio(path, 4, 2, OIIO::TypeDesc::UINT8, px);
}

void expect_rgb(const Rgb& got, const Rgb& want, double tol = 1e-6) {
    EXPECT_NEAR(got.x(), want.x(), tol);
    EXPECT_NEAR(got.y(), want.y(), tol);
    EXPECT_NEAR(got.z(), want.z(), tol);
}

const Rgb kRed(1, 0, 0), kBlue(0, 0, 1);

TEST(AssetFolders, ListImageFilesSortsAndFilters) {
    TempDir dir;
    for (const char* name : {"b.png", "a.jpg", "C.EXR", "z.tiff", "m.jpeg", "h.hdr", "t.bmp",
                             ".hidden.png", "notes.txt", "README", "x.png.bak"})
        put_file(dir / name, "not decoded here");
    fs::create_directories(dir / "sub.png");   // a folder, not a file
    put_file(dir / "sub.png/inner.png", "x");  // not below the folder
    const std::vector<std::string> files = list_image_files(dir.path(), "background images");
    // Byte order: upper case first.
    EXPECT_EQ(files,
              (std::vector<std::string>{dir / "C.EXR", dir / "a.jpg", dir / "b.png", dir / "h.hdr",
                                        dir / "m.jpeg", dir / "t.bmp", dir / "z.tiff"}));
}

TEST(AssetFolders, ListImageFilesThrowsOnAMissingOrEmptyFolder) {
    TempDir dir;
    try {
        list_image_files(dir / "missing", "environment maps");
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "missing");
        EXPECT_NE(e.reason().find("environment maps"), std::string::npos) << e.reason();
    }
    try {
        list_image_files(dir.path(), "background images");
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir.path());
        EXPECT_NE(e.reason().find("holds no background images"), std::string::npos) << e.reason();
    }
    // Only hidden or non-image files: still none.
    put_file(dir / ".a.png", "x");
    put_file(dir / "b.txt", "x");
    EXPECT_THROW(list_image_files(dir.path(), "background images"), Error);
    // A file, not a folder.
    EXPECT_THROW(list_image_files(dir / "b.txt", "background images"), Error);
}

TEST(AssetFolders, BackgroundDecodesSrgbToLinear) {
    TempDir dir;
    write_red_blue_png(dir / "rb.png");
    const BackgroundImages images({dir / "rb.png"});
    EXPECT_EQ(images.size(), 1);
    // Same size: each pixel as it is, sRGB 255 → linear 1.
    const std::vector<Rgb> same = images.frame_background(0, 4, 2, Vec2(0.5, 0.5));
    ASSERT_EQ(same.size(), 8u);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) expect_rgb(same[size_t(y) * 4 + x], x < 2 ? kRed : kBlue);

    // Mid-grey: sRGB 128 → linear ((128/255 + 0.055)/1.055)^2.4.
    write_with_oiio(dir / "grey.png", 1, 1, OIIO::TypeDesc::UINT8,
                    std::vector<std::uint8_t>{128, 128, 128});
    const BackgroundImages grey({dir / "grey.png"});
    const double expected = std::pow((128 / 255.0 + 0.055) / 1.055, 2.4);
    expect_rgb(grey.frame_background(0, 1, 1, Vec2::Zero())[0], Rgb::Constant(float(expected)),
               1e-5);
}

TEST(AssetFolders, BackgroundCoversTheFrameAndCrops) {
    TempDir dir;
    write_red_blue_png(dir / "rb.png");
    const BackgroundImages images({dir / "rb.png"});
    // A square frame of a 2:1 image: scaled to cover its height, the excess width cropped.
    const std::vector<Rgb> left = images.frame_background(0, 2, 2, Vec2(0, 0));
    const std::vector<Rgb> right = images.frame_background(0, 2, 2, Vec2(1, 0));
    const std::vector<Rgb> middle = images.frame_background(0, 2, 2, Vec2(0.5, 0.7));
    for (size_t i = 0; i < 4; ++i) {
        expect_rgb(left[i], kRed);
        expect_rgb(right[i], kBlue);
        expect_rgb(middle[i], i % 2 == 0 ? kRed : kBlue);
    }
    // Out-of-range crops clamp to the ends.
    expect_rgb(images.frame_background(0, 2, 2, Vec2(-3, 0))[0], kRed);
    expect_rgb(images.frame_background(0, 2, 2, Vec2(7, 0))[1], kBlue);

    // Downscaled (area filter): 4×2 → 2×1, nothing to crop.
    const std::vector<Rgb> small = images.frame_background(0, 2, 1, Vec2(0.5, 0.5));
    ASSERT_EQ(small.size(), 2u);
    expect_rgb(small[0], kRed);
    expect_rgb(small[1], kBlue);
    // One pixel covering source x [0.5, 2.5): 1.5 red texels and 0.5 blue ones.
    expect_rgb(images.frame_background(0, 1, 1, Vec2(0.25, 0))[0], Rgb(0.75f, 0, 0.25f));

    // Upscaled: 8×4, the left half red, the right blue.
    const std::vector<Rgb> big = images.frame_background(0, 8, 4, Vec2(0, 0));
    ASSERT_EQ(big.size(), 32u);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) expect_rgb(big[size_t(y) * 8 + x], x < 4 ? kRed : kBlue);

    // A tall frame of the wide image: the crop's x still chooses; its y has nothing to crop.
    const std::vector<Rgb> tall = images.frame_background(0, 1, 4, Vec2(1, 0));
    for (const Rgb& c : tall) expect_rgb(c, kBlue);

    // A tall image in a wide frame: the crop's y chooses between top (red) and bottom (blue).
    std::vector<std::uint8_t> px;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 2; ++x)
            px.insert(px.end(), {std::uint8_t(y < 2 ? 255 : 0), 0, std::uint8_t(y < 2 ? 0 : 255)});
    write_with_oiio(dir / "tall.png", 2, 4, OIIO::TypeDesc::UINT8, px);
    const BackgroundImages tall_image({dir / "tall.png"});
    for (const Rgb& c : tall_image.frame_background(0, 4, 4, Vec2(1, 0))) expect_rgb(c, kRed);
    for (const Rgb& c : tall_image.frame_background(0, 4, 4, Vec2(0, 1))) expect_rgb(c, kBlue);
}

TEST(AssetFolders, BackgroundThatDoesNotDecodeIsNamed) {
    TempDir dir;
    put_file(dir / "bad.png", "this is not a PNG");
    const BackgroundImages images({dir / "bad.png"});
    try {
        images.frame_background(0, 2, 2, Vec2::Zero());
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "bad.png");
    }
}

// An 8×4 lat-long map, 0.1 everywhere but one bright texel (and optionally a bright top row).
struct TestMap {
    static constexpr int kW = 8, kH = 4, kBrightX = 2, kBrightY = 1;
    std::string path;

    TestMap(const TempDir& dir, bool bright_top_row = false) : path(dir / "sky.exr") {
        std::vector<float> px;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                float v = 0.1f;
                if (x == kBrightX && y == kBrightY) v = 10.0f;
                if (bright_top_row && y == 0) v = 5.0f;
                px.insert(px.end(), {v, v, v});
            }
        write_with_oiio(path, kW, kH, OIIO::TypeDesc::FLOAT, px);
    }

    // The direction (map frame, y up) of texel (x, y)'s centre: Environment's mapping.
    static Vec3 texel_direction(int x, int y) {
        const double phi = ((x + 0.5) / kW - 0.5) * 2 * M_PI, theta = (y + 0.5) / kH * M_PI;
        return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
    }
};

TEST(AssetFolders, EnvironmentMapLoadsAndStrengthScalesLinearly) {
    TempDir dir;
    const TestMap map(dir);
    const EnvironmentMaps maps({map.path});
    EXPECT_EQ(maps.size(), 1);
    const Vec3 bright = TestMap::texel_direction(TestMap::kBrightX, TestMap::kBrightY);
    const Vec3 dim = TestMap::texel_direction(6, 2);
    const RigidTransform identity;
    const Environment e1 = maps.environment(0, 1.0, 0.0, Vec3::UnitY(), identity);
    EXPECT_FALSE(e1.is_constant());
    expect_rgb(e1.radiance(bright), Rgb::Constant(10.0f));
    expect_rgb(e1.radiance(dim), Rgb::Constant(0.1f));
    for (double strength : {0.5, 2.0, 3.25}) {
        SCOPED_TRACE(strength);
        const Environment e = maps.environment(0, strength, 0.0, Vec3::UnitY(), identity);
        expect_rgb(e.radiance(bright), Rgb::Constant(float(10 * strength)), 1e-5);
        expect_rgb(e.radiance(dim), Rgb::Constant(float(0.1 * strength)), 1e-6);
        EXPECT_NEAR(e.mean_luminance(), strength * e1.mean_luminance(), 1e-9 * strength);
    }
    // The cached map is not changed by a strength given before.
    expect_rgb(maps.environment(0, 1.0, 0.0, Vec3::UnitY(), identity).radiance(bright),
               Rgb::Constant(10.0f));
    EXPECT_TRUE(maps.environment(0, 0.0, 0.0, Vec3::UnitY(), identity).is_black());
}

TEST(AssetFolders, EnvironmentRotationTurnsAboutUp) {
    TempDir dir;
    const TestMap map(dir);
    const EnvironmentMaps maps({map.path});
    const Vec3 bright = TestMap::texel_direction(TestMap::kBrightX, TestMap::kBrightY);
    const RigidTransform identity;
    for (double angle : {M_PI / 2, M_PI, 1.25 * M_PI}) {
        SCOPED_TRACE(angle);
        const Environment e = maps.environment(0, 1.0, angle, Vec3::UnitY(), identity);
        // The world sees the map turned by the angle about up: the bright texel moves there, and
        // where it was is dim now.
        const Vec3 turned = Eigen::AngleAxisd(angle, Vec3::UnitY()) * bright;
        expect_rgb(e.radiance(turned), Rgb::Constant(10.0f));
        expect_rgb(e.radiance(bright), Rgb::Constant(0.1f));
        EXPECT_NEAR(turned.y(), bright.y(), 1e-12);  // same height above the horizon
    }
    // A full turn is no turn.
    expect_rgb(maps.environment(0, 1.0, 2 * M_PI, Vec3::UnitY(), identity).radiance(bright),
               Rgb::Constant(10.0f));
}

TEST(AssetFolders, EnvironmentFollowsTheCameraAndUp) {
    TempDir dir;
    const TestMap map(dir, /*bright_top_row=*/true);
    const EnvironmentMaps maps({map.path});
    // Seen from a camera, directions are the camera's: the world direction d is R·d there.
    const RigidTransform cam_from_world{
        Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix(), Vec3(5, 6, 7)};
    const Vec3 bright = TestMap::texel_direction(TestMap::kBrightX, TestMap::kBrightY);
    const Environment e = maps.environment(0, 1.0, 0.0, Vec3::UnitY(), cam_from_world);
    expect_rgb(e.radiance(cam_from_world.R * bright), Rgb::Constant(10.0f));
    expect_rgb(e.radiance(cam_from_world.R * Vec3::UnitY()), Rgb::Constant(5.0f));

    // The map's zenith (row 0) lies along the world's up, whichever axis that is.
    for (const Vec3& up :
         {Vec3(Vec3::UnitZ()), Vec3(-Vec3::UnitX()), Vec3(0, -2, 0), Vec3(1, 1, 1)}) {
        SCOPED_TRACE(up.transpose());
        const Environment u = maps.environment(0, 1.0, 0.3, up, RigidTransform{});
        expect_rgb(u.radiance(up.normalized()), Rgb::Constant(5.0f));
        expect_rgb(u.radiance(-up.normalized()), Rgb::Constant(0.1f));
    }
}

TEST(AssetFolders, EnvironmentMapThatDoesNotLoadIsNamed) {
    TempDir dir;
    put_file(dir / "bad.exr", "not an EXR");
    const EnvironmentMaps maps({dir / "bad.exr"});
    try {
        maps.environment(0, 1.0, 0.0, Vec3::UnitY(), RigidTransform{});
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "bad.exr");
    }
}

}  // namespace
}  // namespace ov9d
