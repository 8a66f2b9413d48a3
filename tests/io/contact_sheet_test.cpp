// The contact sheet: box-filtered thumbnails with exact means, the sheet's size from its rows
// and columns, each thumbnail's pixels where its row and column put them.
#include "ov9d/io/contact_sheet.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>

#include "io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using Colour = std::array<std::uint8_t, 3>;

Rgb8Image solid(int w, int h, const Colour& c) {
    Rgb8Image img{w, h, 3, {}};
    for (int i = 0; i < w * h; ++i) img.pixels.insert(img.pixels.end(), c.begin(), c.end());
    return img;
}

Colour pixel(const Rgb8Image& img, int x, int y) {
    return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)};
}

const Colour kA{10, 21, 30}, kB{201, 100, 51};
const Colour kSheetBackground{24, 24, 24};

TEST(ContactSheet, DownscaleAveragesBlocks) {
    // Left half A, right half B: each output pixel is its half's colour.
    Rgb8Image halves = solid(4, 2, kA);
    for (int y = 0; y < 2; ++y)
        for (int x = 2; x < 4; ++x)
            for (int c = 0; c < 3; ++c) halves.at(x, y, c) = kB[size_t(c)];
    const Rgb8Image small = downscale_rgb(halves, 2);
    ASSERT_EQ(small.width, 2);
    ASSERT_EQ(small.height, 1);
    ASSERT_EQ(small.channels, 3);
    EXPECT_EQ(pixel(small, 0, 0), kA);
    EXPECT_EQ(pixel(small, 1, 0), kB);

    // Top row A, bottom row B: every output pixel is their mean, rounded half up.
    Rgb8Image rows = solid(4, 2, kA);
    for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c) rows.at(x, 1, c) = kB[size_t(c)];
    const Rgb8Image mixed = downscale_rgb(rows, 2);
    ASSERT_EQ(mixed.width, 2);
    ASSERT_EQ(mixed.height, 1);
    // (10+201)/2 = 105.5 → 106, (21+100)/2 = 60.5 → 61, (30+51)/2 = 40.5 → 41.
    const Colour mean{106, 61, 41};
    EXPECT_EQ(pixel(mixed, 0, 0), mean);
    EXPECT_EQ(pixel(mixed, 1, 0), mean);
}

TEST(ContactSheet, DownscaleKeepsTheAspectRatioAndCopiesSmallImages) {
    const Rgb8Image big = solid(8, 6, kA);
    const Rgb8Image half = downscale_rgb(big, 4);
    EXPECT_EQ(half.width, 4);
    EXPECT_EQ(half.height, 3);
    EXPECT_EQ(half.pixels, solid(4, 3, kA).pixels);

    // No wider than asked: copied as is.
    const Rgb8Image same = downscale_rgb(big, 8);
    EXPECT_EQ(same.width, 8);
    EXPECT_EQ(same.pixels, big.pixels);
    EXPECT_EQ(downscale_rgb(big, 20).pixels, big.pixels);

    // A non-integer ratio: 5 → 2 pixels averages columns [0, 2) and [2, 5).
    Rgb8Image ramp{5, 1, 3, {}};
    for (int x = 0; x < 5; ++x)
        for (int c = 0; c < 3; ++c) ramp.pixels.push_back(std::uint8_t(10 * x + c));
    const Rgb8Image two = downscale_rgb(ramp, 2);
    ASSERT_EQ(two.width, 2);
    ASSERT_EQ(two.height, 1);  // never 0 rows
    EXPECT_EQ(pixel(two, 0, 0), (Colour{5, 6, 7}));
    EXPECT_EQ(pixel(two, 1, 0), (Colour{30, 31, 32}));
}

TEST(ContactSheet, SizeAndThumbnailPlacement) {
    const Colour colours[4] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {200, 100, 50}};
    std::vector<ContactSheetRow> rows(2);
    rows[0].label = "bottle_001";
    for (int k = 0; k < 3; ++k) rows[0].thumbnails.push_back(solid(8, 6, colours[k]));
    rows[1].label = "can_001";
    rows[1].thumbnails.push_back(solid(8, 6, colours[3]));

    const int thumb = 4;  // 8×6 → 4×3
    const Rgb8Image sheet = make_contact_sheet(rows, thumb, "");
    const int label = 96;  // the label column is at least 96 wide
    ASSERT_EQ(sheet.width, label + 3 * (thumb + 2));
    ASSERT_EQ(sheet.height, 2 * (3 + 2) + 2);
    ASSERT_EQ(sheet.channels, 3);
    ASSERT_EQ(sheet.pixels.size(), size_t(sheet.width) * sheet.height * 3);

    for (int y = 0; y < sheet.height; ++y)
        for (int x = 0; x < sheet.width; ++x) {
            Colour expected = kSheetBackground;
            if (x >= label) {
                const int column = (x - label) / (thumb + 2), dx = (x - label) % (thumb + 2);
                const int row = (y - 2) / (3 + 2), dy = (y - 2) % (3 + 2);
                if (y >= 2 && dx < thumb && dy < 3 &&
                    size_t(column) < rows[size_t(row)].thumbnails.size())
                    expected = colours[row == 0 ? column : 3];
            }
            ASSERT_EQ(pixel(sheet, x, y), expected) << "at " << x << ", " << y;
        }
}

TEST(ContactSheet, WideThumbnailsWidenTheLabelColumn) {
    std::vector<ContactSheetRow> rows(1);
    rows[0].thumbnails = {solid(8, 6, kA), solid(8, 6, kB)};
    // Thumbnails narrower than the width are copied unscaled; the label column is the width.
    const Rgb8Image sheet = make_contact_sheet(rows, 128, "");
    EXPECT_EQ(sheet.width, 128 + 2 * (128 + 2));
    EXPECT_EQ(sheet.height, 6 + 2 + 2);
    EXPECT_EQ(pixel(sheet, 128, 2), kA);
    EXPECT_EQ(pixel(sheet, 128 + 7, 2 + 5), kA);
    EXPECT_EQ(pixel(sheet, 128 + 8, 2), kSheetBackground);
    EXPECT_EQ(pixel(sheet, 128 + 130, 2), kB);
}

TEST(ContactSheet, LabelsGoInTheLabelColumnOnly) {
    const std::string font = kPreviewFontPath;
    if (!std::filesystem::is_regular_file(font)) GTEST_SKIP() << "no font at " << font;
    std::vector<ContactSheetRow> rows(1);
    rows[0].label = "bottle_001";
    rows[0].thumbnails = {solid(64, 48, kA)};
    const Rgb8Image plain = make_contact_sheet(rows, 64, "");
    const Rgb8Image labelled = make_contact_sheet(rows, 64, font);
    ASSERT_EQ(labelled.width, plain.width);
    ASSERT_EQ(labelled.height, plain.height);
    int changed = 0;
    for (int y = 0; y < plain.height; ++y)
        for (int x = 0; x < plain.width; ++x) {
            if (pixel(plain, x, y) == pixel(labelled, x, y)) continue;
            ++changed;
            EXPECT_LT(x, 96) << "text outside the label column at " << x << ", " << y;
        }
    EXPECT_GT(changed, 20);
}

TEST(ContactSheet, NothingToShowThrows) {
    EXPECT_THROW(make_contact_sheet({}, 128, ""), Error);
    std::vector<ContactSheetRow> empty_rows(2);
    empty_rows[0].label = "a";
    EXPECT_THROW(make_contact_sheet(empty_rows, 128, ""), Error);
    io_test::TempDir dir;
    EXPECT_THROW(write_contact_sheet_png(dir / "contact_sheet.png", empty_rows, 128, ""), Error);
    EXPECT_TRUE(io_test::folder_entries(dir.path()).empty());
}

TEST(ContactSheet, WrittenPngHoldsTheSheet) {
    io_test::TempDir dir;
    std::vector<ContactSheetRow> rows(1);
    rows[0].thumbnails = {solid(8, 6, kA)};
    write_contact_sheet_png(dir / "contact_sheet.png", rows, 4, "");
    EXPECT_EQ(io_test::folder_entries(dir.path()), std::vector<std::string>{"contact_sheet.png"});
    const Rgb8Image back = read_rgb_image(dir / "contact_sheet.png");
    EXPECT_EQ(back.pixels, make_contact_sheet(rows, 4, "").pixels);
}

}  // namespace
}  // namespace ov9d
