// preview.png: four panels of the frame's size under a label band, in the documented colours.
#include "ov9d/io/preview.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "io_test_util.h"
#include "ov9d/core/error.h"
#include "ov9d/io/rgb_image.h"

namespace ov9d {
namespace {

using io_test::folder_entries;
using io_test::TempDir;

constexpr int W = 40, H = 30;

struct Frame {
    Rgb8Image rgb;
    std::vector<float> depth_mm;
    MaskImage a, b;
    NocsMap nocs;
    PreviewInputs inputs() const {
        PreviewInputs in;
        in.rgb = &rgb;
        in.depth_mm = &depth_mm;
        in.masks_visib = {&a, &b};
        in.nocs = &nocs;
        return in;
    }
};

// Two objects: a on the left half (depth 500…519 by column), b on the right half's top rows.
Frame make_frame() {
    Frame f;
    f.rgb.width = W;
    f.rgb.height = H;
    f.rgb.channels = 3;
    f.rgb.pixels.resize(W * H * 3);
    for (size_t i = 0; i < f.rgb.pixels.size(); ++i) f.rgb.pixels[i] = std::uint8_t(i * 7);
    f.depth_mm.assign(W * H, 0.0f);
    for (MaskImage* m : {&f.a, &f.b}) {
        m->width = W;
        m->height = H;
        m->pixels.assign(W * H, 0);
    }
    f.nocs.width = W;
    f.nocs.height = H;
    f.nocs.nocs.assign(W * H, Eigen::Vector3f::Zero());
    f.nocs.visible.assign(W * H, 0);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t p = size_t(y) * W + x;
            if (x < W / 2) {
                f.a.pixels[p] = 1;
                f.depth_mm[p] = 500.0f + x;
            } else if (y < 10) {
                f.b.pixels[p] = 1;
                f.depth_mm[p] = 700.0f;
            }
            if (f.a.pixels[p] || f.b.pixels[p]) {
                f.nocs.visible[p] = 1;
                f.nocs.nocs[p] = Eigen::Vector3f(x / float(W), y / float(H), 0.5f);
            }
        }
    return f;
}

std::array<std::uint8_t, 3> pixel(const Rgb8Image& img, int x, int y) {
    return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)};
}
std::array<std::uint8_t, 3> bytes(const Eigen::Vector3f& c) {
    return {std::uint8_t(std::lround(c.x() * 255)), std::uint8_t(std::lround(c.y() * 255)),
            std::uint8_t(std::lround(c.z() * 255))};
}

TEST(Preview, PanelsHoldTheFrameInTheDocumentedColours) {
    const Frame f = make_frame();
    const Rgb8Image img = make_preview(f.inputs(), "");
    ASSERT_EQ(img.width, 4 * W);
    const int band = img.height - H;
    ASSERT_GT(band, 8);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t p = size_t(y) * W + x;
            const int yy = band + y;
            EXPECT_EQ(pixel(img, x, yy),
                      (std::array<std::uint8_t, 3>{f.rgb.pixels[3 * p], f.rgb.pixels[3 * p + 1],
                                                   f.rgb.pixels[3 * p + 2]}));
            const std::array<std::uint8_t, 3> black{0, 0, 0};
            if (f.depth_mm[p] == 0) {
                EXPECT_EQ(pixel(img, W + x, yy), black);
            }
            const std::array<std::uint8_t, 3> mask_colour = f.a.pixels[p] ? bytes(object_colour(0))
                                                            : f.b.pixels[p]
                                                                ? bytes(object_colour(1))
                                                                : black;
            EXPECT_EQ(pixel(img, 2 * W + x, yy), mask_colour);
            EXPECT_EQ(pixel(img, 3 * W + x, yy), f.nocs.visible[p] ? bytes(f.nocs.nocs[p]) : black);
        }
    // Depth normalised over valid pixels (500…700 mm): nearest brightest, farthest darkest.
    EXPECT_EQ(pixel(img, W + 0, band), bytes(depth_ramp(1)));
    EXPECT_EQ(pixel(img, W + W - 1, band), bytes(depth_ramp(0)));
    EXPECT_NE(bytes(object_colour(0)), bytes(object_colour(1)));
}

TEST(Preview, LabelsNeedTheFontAndItsAbsenceIsNoError) {
    const Frame f = make_frame();
    const Rgb8Image blank = make_preview(f.inputs(), "/nonexistent/font.ttf");
    const int band = blank.height - H;
    std::set<int> band_values;
    for (int y = 0; y < band; ++y)
        for (int x = 0; x < blank.width; ++x) band_values.insert(blank.at(x, y, 0));
    EXPECT_EQ(band_values.size(), 1u);
    if (!std::filesystem::exists(kPreviewFontPath)) GTEST_SKIP() << "no " << kPreviewFontPath;
    const Rgb8Image labelled = make_preview(f.inputs());
    int text_pixels = 0;
    for (int y = 0; y < band; ++y)
        for (int x = 0; x < labelled.width; ++x)
            text_pixels += labelled.at(x, y, 0) != blank.at(x, y, 0);
    EXPECT_GT(text_pixels, 20);
    // The labels stay in the band.
    for (int y = band; y < labelled.height; ++y)
        for (int x = 0; x < labelled.width; ++x)
            ASSERT_EQ(labelled.at(x, y, 1), blank.at(x, y, 1)) << x << "," << y;
}

TEST(Preview, DepthRampLuminanceRises) {
    double previous = -1;
    for (int k = 0; k <= 100; ++k) {
        const Eigen::Vector3f c = depth_ramp(k / 100.0f);
        const double lum = 0.2126 * c.x() + 0.7152 * c.y() + 0.0722 * c.z();
        EXPECT_GT(lum, previous) << k;
        previous = lum;
    }
}

TEST(Preview, WritesAPngAtomicallyAndRejectsMismatchedInputs) {
    TempDir dir;
    Frame f = make_frame();
    write_preview_png(dir / "preview.png", f.inputs());
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"preview.png"});
    const Rgb8Image back = read_rgb_image(dir / "preview.png");
    EXPECT_EQ(back.pixels, make_preview(f.inputs()).pixels);

    f.depth_mm.pop_back();
    EXPECT_THROW(make_preview(f.inputs()), Error);
    PreviewInputs none;
    EXPECT_THROW(make_preview(none), Error);
}

}  // namespace
}  // namespace ov9d
