// The fast mask PNG decoder against OpenImageIO: the same pixels for the masks ov9d and other
// tools write, every PNG row filter, and damaged files refused rather than misread.
#include <gtest/gtest.h>
#include <libdeflate.h>

#include <cstdlib>
#include <filesystem>

#include "../common/error_text.h"
#include "../common/temp_dir.h"
#include "ov9d/core/rng.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/grey_png.h"
#include "ov9d/io/image_file.h"

namespace ov9d {
namespace {

void put_u32(std::string* out, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out->push_back(char((v >> s) & 0xff));
}

void put_chunk(std::string* png, const std::string& type, const std::string& data) {
    put_u32(png, std::uint32_t(data.size()));
    const std::string body = type + data;
    png->append(body);
    put_u32(png, std::uint32_t(libdeflate_crc32(0, body.data(), body.size())));
}

int paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
}

// An 8-bit grey PNG of `image` whose row y uses filter filters[y % size]: written here, by the
// PNG specification, so every filter is exercised whatever OIIO's writer would choose.
std::string grey_png(const MaskImage& image, const std::vector<int>& filters) {
    const int w = image.width;
    std::string raw;
    for (int y = 0; y < image.height; ++y) {
        const int f = filters[size_t(y) % filters.size()];
        raw.push_back(char(f));
        for (int x = 0; x < w; ++x) {
            const int cur = image.at(x, y), left = x ? image.at(x - 1, y) : 0;
            const int up = y ? image.at(x, y - 1) : 0, ul = (x && y) ? image.at(x - 1, y - 1) : 0;
            const int pred = f == 0   ? 0
                             : f == 1 ? left
                             : f == 2 ? up
                             : f == 3 ? (left + up) / 2
                                      : paeth(left, up, ul);
            raw.push_back(char((cur - pred) & 0xff));
        }
    }
    libdeflate_compressor* c = libdeflate_alloc_compressor(6);
    std::string z(libdeflate_zlib_compress_bound(c, raw.size()), '\0');
    z.resize(libdeflate_zlib_compress(c, raw.data(), raw.size(), z.data(), z.size()));
    libdeflate_free_compressor(c);
    std::string png = "\x89PNG\r\n\x1a\n";
    std::string ihdr;
    put_u32(&ihdr, std::uint32_t(w));
    put_u32(&ihdr, std::uint32_t(image.height));
    ihdr += std::string("\x08\x00\x00\x00\x00", 5);
    put_chunk(&png, "IHDR", ihdr);
    put_chunk(&png, "tEXt", std::string("Software\0test", 13));
    put_chunk(&png, "IDAT", z.substr(0, z.size() / 2));  // split across two IDAT chunks
    put_chunk(&png, "IDAT", z.substr(z.size() / 2));
    put_chunk(&png, "IEND", "");
    return png;
}

MaskImage noise(int w, int h, std::uint64_t seed) {
    MaskImage m;
    m.width = w;
    m.height = h;
    Rng rng(seed);
    for (int i = 0; i < w * h; ++i) m.pixels.push_back(std::uint8_t(rng.below(256)));
    return m;
}

TEST(GreyPng, EveryRowFilterDecodesToTheSamePixelsAsOpenImageIO) {
    const MaskImage image = noise(37, 23, 5);
    for (const std::vector<int>& filters :
         std::vector<std::vector<int>>{{0}, {1}, {2}, {3}, {4}, {0, 1, 2, 3, 4}}) {
        const std::string png = grey_png(image, filters);
        const auto fast = decode_grey8_png(png, "t.png");
        ASSERT_TRUE(fast.has_value());
        EXPECT_EQ(fast->pixels, image.pixels) << "filter " << filters[0];
        const MaskImage oiio = decode_image<std::uint8_t>(png, "png", 1, "mask PNG", "t.png");
        EXPECT_EQ(oiio.pixels, image.pixels);
    }
}

TEST(GreyPng, MasksWrittenByOpenImageIOReadTheSameBothWays) {
    test::TempDir dir;
    for (int trial = 0; trial < 6; ++trial) {
        MaskImage m = noise(64 + trial * 17, 48 + trial * 5, std::uint64_t(trial));
        for (auto& p : m.pixels) p = p < 200 ? 0 : 255;  // blobs of set pixels, as masks have
        const std::string path = dir / ("m" + std::to_string(trial) + ".png");
        write_mask_png(path, m);
        const std::string bytes = read_file(path);
        const auto fast = decode_grey8_png(bytes, path);
        ASSERT_TRUE(fast.has_value()) << "OIIO's own masks take the fast path";
        EXPECT_EQ(fast->pixels,
                  decode_image<std::uint8_t>(bytes, "png", 1, "mask PNG", path).pixels);
        EXPECT_EQ(read_mask_png(path).pixels, m.pixels);
    }
}

TEST(GreyPng, OtherKindsGoToOpenImageIOAndDamageIsAnError) {
    Image<std::uint8_t> rgb;
    rgb.width = 4;
    rgb.height = 3;
    rgb.channels = 3;
    rgb.pixels.assign(36, 7);
    EXPECT_FALSE(decode_grey8_png(encode_image(rgb, "png", "", "rgb", "rgb.png"), "rgb.png"));
    Image<std::uint16_t> depth;
    depth.width = 4;
    depth.height = 3;
    depth.pixels.assign(12, 700);
    EXPECT_FALSE(decode_grey8_png(encode_image(depth, "png", "", "d", "d.png"), "d.png"));

    const std::string good = grey_png(noise(8, 8, 1), {4});
    std::string bad_crc = good;
    bad_crc[bad_crc.size() / 2] ^= 0x40;  // inside the first IDAT's data
    EXPECT_NE(test::error_of([&] { decode_grey8_png(bad_crc, "m.png"); }).find("fails its CRC"),
              std::string::npos);
    // Cut short: not decodable here; read_mask_png's OIIO path names it truncated.
    EXPECT_FALSE(decode_grey8_png(good.substr(0, good.size() - 20), "m.png"));
    test::TempDir dir;
    const std::string cut = dir.write("cut.png", good.substr(0, good.size() - 20));
    EXPECT_NE(test::error_of([&] { read_mask_png(cut); }).find("truncated PNG"), std::string::npos);
}

}  // namespace
}  // namespace ov9d
