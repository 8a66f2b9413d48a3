#include "ov9d/io/bop_images.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using io_test::folder_entries;
using io_test::get_file;
using io_test::put_file;
using io_test::TempDir;

DepthImage depth_3x2() {
    DepthImage d;
    d.width = 3;
    d.height = 2;
    d.pixels = {0, 1, 255, 256, 65535, 12345};
    return d;
}

// The reason of the Error that `read` throws for `path`, checking that it names the file.
template <typename Read>
std::string read_failure(Read read, const std::string& path) {
    try {
        read(path);
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), path);
        return e.reason();
    }
    ADD_FAILURE() << "read " << path;
    return "";
}

TEST(BopImages, DepthRoundTripIsExactSixteenBitGray) {
    TempDir dir;
    const std::string path = dir / "000000.png";
    write_depth_png(path, depth_3x2());
    const DepthImage back = read_depth_png(path);
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 2);
    EXPECT_EQ(back.channels, 1);
    EXPECT_EQ(back.pixels, depth_3x2().pixels);
    EXPECT_EQ(back.at(1, 1), 65535);  // (x, y): second column, bottom row
    EXPECT_EQ(back.at(2, 0), 255);

    // PNG's IHDR: bit depth 16, colour type 0 (gray), as bop_toolkit's readers expect.
    const std::string bytes = get_file(path);
    ASSERT_GT(bytes.size(), 26u);
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
    EXPECT_EQ(int(bytes[24]), 16);
    EXPECT_EQ(int(bytes[25]), 0);
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"000000.png"});

    // Same pixels, same bytes: reruns are comparable file by file.
    write_depth_png(dir / "again.png", depth_3x2());
    EXPECT_EQ(get_file(dir / "again.png"), bytes);
}

TEST(BopImages, MaskIsBinaryOnWriteAndRead) {
    TempDir dir;
    MaskImage m;
    m.width = 2;
    m.height = 2;
    m.pixels = {0, 1, 200, 255};
    write_mask_png(dir / "000000_000000.png", m);
    const MaskImage back = read_mask_png(dir / "000000_000000.png");
    EXPECT_EQ(back.pixels, (std::vector<std::uint8_t>{0, 255, 255, 255}));
    const std::string bytes = get_file(dir / "000000_000000.png");
    EXPECT_EQ(int(bytes[24]), 8);
    EXPECT_EQ(int(bytes[25]), 0);
}

TEST(BopImages, TruncatedAndGarbageFilesAreErrors) {
    TempDir dir;
    DepthImage big;
    big.width = 64;
    big.height = 64;
    for (int i = 0; i < 64 * 64; ++i) big.pixels.push_back(std::uint16_t(i * 977));  // noisy
    write_depth_png(dir / "whole.png", big);
    const std::string bytes = get_file(dir / "whole.png");
    put_file(dir / "truncated.png", bytes.substr(0, bytes.size() / 2));
    EXPECT_EQ(read_failure(read_depth_png, dir / "truncated.png")
                  .rfind("cannot read depth PNG: truncated PNG (chunk IDAT at byte ", 0),
              0u);
    // Only IEND missing: libpng would decode it, but a cut-off file is not a finished file.
    put_file(dir / "no_end.png", bytes.substr(0, bytes.size() - 12));
    EXPECT_EQ(read_failure(read_depth_png, dir / "no_end.png"),
              "cannot read depth PNG: truncated PNG (" + std::to_string(bytes.size() - 12) +
                  " bytes, no IEND chunk)");
    put_file(dir / "header_only.png", bytes.substr(0, 20));
    EXPECT_EQ(
        read_failure(read_depth_png, dir / "header_only.png"),
        "cannot read depth PNG: truncated PNG (chunk IHDR at byte 8 needs 25 bytes, 12 left)");
    // Whole chunks, corrupt pixel data: libpng's CRC check catches it.
    std::string corrupt = bytes;
    corrupt[corrupt.size() / 2] = char(corrupt[corrupt.size() / 2] ^ 0x55);
    put_file(dir / "corrupt.png", corrupt);
    EXPECT_EQ(read_failure(read_depth_png, dir / "corrupt.png").rfind("cannot decode depth PNG", 0),
              0u);

    put_file(dir / "garbage.png", "this is not a PNG file at all");
    EXPECT_EQ(read_failure(read_mask_png, dir / "garbage.png"),
              "cannot read mask PNG: not a PNG file");
    put_file(dir / "empty.png", "");
    EXPECT_EQ(read_failure(read_depth_png, dir / "empty.png"),
              "cannot read depth PNG: not a PNG file (empty)");
    EXPECT_EQ(read_failure(read_depth_png, dir / "missing.png"),
              "cannot read: No such file or directory");
}

TEST(BopImages, WrongChannelsOrBitDepthAreErrors) {
    TempDir dir;
    const std::string rgb = dir / "rgb.png";
    {
        auto out = OIIO::ImageOutput::create(rgb);
        ASSERT_TRUE(out);
        const std::vector<std::uint16_t> pixels(4 * 4 * 3, 1000);
        ASSERT_TRUE(out->open(rgb, OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::UINT16)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, pixels.data()));
        ASSERT_TRUE(out->close());
    }
    EXPECT_EQ(read_failure(read_depth_png, rgb), "depth PNG has 3 channels, expected 1");

    MaskImage m;
    m.width = m.height = 1;
    m.pixels = {255};
    write_mask_png(dir / "mask.png", m);
    EXPECT_EQ(read_failure(read_depth_png, dir / "mask.png"),
              "depth PNG has uint8 pixels, expected uint16");
    write_depth_png(dir / "depth.png", depth_3x2());
    EXPECT_EQ(read_failure(read_mask_png, dir / "depth.png"),
              "mask PNG has uint16 pixels, expected uint8");
}

TEST(BopImages, BadWritesThrowAndLeaveNothing) {
    TempDir dir;
    EXPECT_THROW(write_depth_png(dir / "missing/000000.png", depth_3x2()), Error);
    DepthImage wrong = depth_3x2();
    wrong.pixels.pop_back();
    EXPECT_THROW(write_depth_png(dir / "000000.png", wrong), Error);
    EXPECT_TRUE(folder_entries(dir.path()).empty());
}

TEST(BopImages, DepthMmToPngRoundsAndClamps) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<float> mm = {0.0f, 100.04f, 100.06f, 6553.5f, 7000.0f, -5.0f, nan, inf};
    const DepthImage d = depth_mm_to_png(mm, 4, 2, 0.1);
    EXPECT_EQ(d.width, 4);
    EXPECT_EQ(d.height, 2);
    EXPECT_EQ(d.pixels, (std::vector<std::uint16_t>{0, 1000, 1001, 65535, 65535, 0, 0, 0}));

    // Ties to even, as numpy.round.
    const DepthImage ties = depth_mm_to_png({0.4f, 0.5f, 1.5f, 2.5f, 3.5f, 812.7f}, 6, 1, 1.0);
    EXPECT_EQ(ties.pixels, (std::vector<std::uint16_t>{0, 0, 2, 2, 4, 813}));
    EXPECT_EQ(depth_mm_to_png({1.25f}, 1, 1, 0.5).pixels[0], 2);

    EXPECT_THROW(depth_mm_to_png(mm, 3, 2, 0.1), Error);
    EXPECT_THROW(depth_mm_to_png(mm, 4, 2, 0.0), Error);
}

}  // namespace
}  // namespace ov9d

namespace ov9d {
namespace {

TEST(BopImages, DepthScaleGrowsAlongOneTwoFiveOnlyWhenDepthWouldClamp) {
    // 6553.5 mm is the last depth 0.1 mm holds (65535 levels; 65535.5 rounds up to 65536).
    EXPECT_EQ(depth_scale_to_fit({0, 1000, 6553.4f}, 0.1), 0.1);
    EXPECT_EQ(depth_scale_to_fit({6553.6f}, 0.1), 0.2);
    EXPECT_EQ(depth_scale_to_fit({13107.0f}, 0.1), 0.2);
    EXPECT_EQ(depth_scale_to_fit({13107.2f}, 0.1), 0.5);
    EXPECT_EQ(depth_scale_to_fit({24700.0f}, 0.1), 0.5);  // a 5 m object at 5 diagonals
    EXPECT_EQ(depth_scale_to_fit({70000.0f}, 0.1), 2.0);
    EXPECT_EQ(depth_scale_to_fit({4.0e8f}, 0.1), 10000.0);
    // The recipe's own value when it fits, also off the 1-2-5 sequence; the next above it if not.
    EXPECT_EQ(depth_scale_to_fit({9000.0f}, 0.15), 0.15);
    EXPECT_EQ(depth_scale_to_fit({10000.0f}, 0.15), 0.2);
    // No surface does not count.
    EXPECT_EQ(depth_scale_to_fit({0, INFINITY, NAN, -5}, 0.1), 0.1);
    EXPECT_THROW(depth_scale_to_fit({1}, 0), Error);
    // What it picks holds the depth, and depth_mm_to_png then stores it without clamping.
    const double scale = depth_scale_to_fit({24700.0f, 500.0f}, 0.1);
    const DepthImage png = depth_mm_to_png({24700.0f, 500.0f}, 2, 1, scale);
    EXPECT_EQ(png.pixels[0], 49400);
    EXPECT_EQ(png.pixels[1], 1000);
}

}  // namespace
}  // namespace ov9d
