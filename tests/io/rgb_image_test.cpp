// RGB images: PNG exact, JPEG at quality 95, atomic writes, format by extension.
#include "ov9d/io/rgb_image.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using io_test::folder_entries;
using io_test::get_file;
using io_test::TempDir;

// A smooth gradient with a bright square: something JPEG keeps well, PNG exactly.
Rgb8Image gradient(int w = 64, int h = 48) {
    Rgb8Image img;
    img.width = w;
    img.height = h;
    img.channels = 3;
    img.pixels.resize(size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool square = x > 20 && x < 40 && y > 10 && y < 30;
            img.at(x, y, 0) = std::uint8_t(square ? 240 : 4 * x);
            img.at(x, y, 1) = std::uint8_t(square ? 230 : 5 * y);
            img.at(x, y, 2) = std::uint8_t(square ? 20 : 128);
        }
    return img;
}

// The first value of the JPEG's first quantisation table (the luminance DC step). libjpeg
// scales its base table (DC 16) by 200 − 2q percent for quality q ≥ 50: q = 95 → 2,
// OIIO's default q = 98 → 1.
int first_quant_value(const std::string& jpeg) {
    for (size_t i = 2; i + 5 < jpeg.size(); ++i)
        if (std::uint8_t(jpeg[i]) == 0xFF && std::uint8_t(jpeg[i + 1]) == 0xDB)
            return std::uint8_t(jpeg[i + 5]);  // FFDB, length (2), Pq/Tq (1), values
    return -1;
}

TEST(RgbImage, PngRoundTripIsExact) {
    TempDir dir;
    const Rgb8Image img = gradient();
    write_rgb_image(dir / "000000.png", img);
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"000000.png"});
    const Rgb8Image back = read_rgb_image(dir / "000000.png");
    EXPECT_EQ(back.width, img.width);
    EXPECT_EQ(back.height, img.height);
    EXPECT_EQ(back.pixels, img.pixels);
    EXPECT_EQ(get_file(dir / "000000.png").substr(1, 3), "PNG");
}

TEST(RgbImage, JpegIsQuality95AndClose) {
    TempDir dir;
    const Rgb8Image img = gradient();
    write_rgb_image(dir / "000000.jpg", img);
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"000000.jpg"});
    const std::string bytes = get_file(dir / "000000.jpg");
    EXPECT_EQ(std::uint8_t(bytes[0]), 0xFF);
    EXPECT_EQ(std::uint8_t(bytes[1]), 0xD8);
    EXPECT_EQ(first_quant_value(bytes), 2);

    const Rgb8Image back = read_rgb_image(dir / "000000.jpg");
    ASSERT_EQ(back.pixels.size(), img.pixels.size());
    double err = 0;
    for (size_t i = 0; i < img.pixels.size(); ++i)
        err += std::abs(int(back.pixels[i]) - int(img.pixels[i]));
    EXPECT_LT(err / img.pixels.size(), 3.0);
}

TEST(RgbImage, FormatsAndErrors) {
    EXPECT_EQ(parse_rgb_format("png"), RgbFormat::Png);
    EXPECT_EQ(parse_rgb_format("jpg"), RgbFormat::Jpeg);
    EXPECT_EQ(parse_rgb_format("jpeg"), RgbFormat::Jpeg);
    EXPECT_THROW(parse_rgb_format("tiff"), Error);
    EXPECT_STREQ(rgb_extension(RgbFormat::Jpeg), ".jpg");
    EXPECT_EQ(rgb_format_of_path("a/B.JPEG"), RgbFormat::Jpeg);

    TempDir dir;
    try {
        write_rgb_image(dir / "x.tif", gradient());
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "x.tif");
    }
    Rgb8Image grey = gradient();
    grey.channels = 1;
    EXPECT_THROW(write_rgb_image(dir / "g.png", grey), Error);
    EXPECT_THROW(read_rgb_image(dir / "missing.png"), Error);
    EXPECT_TRUE(folder_entries(dir.path()).empty());
}

}  // namespace
}  // namespace ov9d
