// NOCS maps on disk: exact 16-bit values, exact floats, zeros where no object is visible.
#include "ov9d/io/nocs_image.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io_test_util.h"
#include "ov9d/core/error.h"
#include "ov9d/io/bop_images.h"

namespace ov9d {
namespace {

using io_test::folder_entries;
using io_test::get_file;
using io_test::put_file;
using io_test::TempDir;

// 4×3 with the interesting cases: ends of the range, a tie of the rounding, values outside
// [0, 1], a NaN, and invisible pixels holding garbage.
NocsMap sample_map() {
    NocsMap m;
    m.width = 4;
    m.height = 3;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    m.nocs = {
        {0, 0, 0},           {1, 1, 1},          {0.5f, 0.25f, 0.75f},  {1e-6f, 0.99999f, 0.3f},
        {-0.2f, 1.3f, 0.5f}, {nan, 0.5f, 0.5f},  {0.7f, 0.7f, 0.7f},    {0.123456f, 0.6543f, 0.9f},
        {0.2f, 0.4f, 0.6f},  {0.9f, 0.1f, 0.5f}, {0.33f, 0.66f, 0.99f}, {0.5f, 0.5f, 0.5f}};
    m.visible = {1, 1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 0};
    return m;
}

// The stored value by the format's definition, computed here without the code under test.
std::uint16_t expected_value(const NocsMap& m, size_t p, int c) {
    const float v = m.nocs[p][c];
    if (!m.visible[p] || !std::isfinite(m.nocs[p].x()) || !std::isfinite(m.nocs[p].y()) ||
        !std::isfinite(m.nocs[p].z()))
        return 0;
    return std::uint16_t(std::lround(std::min(1.0, std::max(0.0, double(v))) * 65535.0));
}

TEST(NocsPng, RoundTripIsExact) {
    TempDir dir;
    const NocsMap m = sample_map();
    write_nocs_png(dir / "000000.png", m);
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"000000.png"});

    const NocsPngImage png = read_nocs_png(dir / "000000.png");
    ASSERT_EQ(png.width, 4);
    ASSERT_EQ(png.height, 3);
    ASSERT_EQ(png.channels, 3);
    EXPECT_EQ(png.pixels, nocs_to_png_values(m).pixels);
    for (size_t p = 0; p < m.nocs.size(); ++p)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(png.at(p % 4, p / 4, c), expected_value(m, p, c));
    EXPECT_EQ(png.at(1, 0, 0), 65535);
    EXPECT_EQ(png.at(2, 0, 1), 16384);  // 0.25 · 65535 = 16383.75

    const NocsMap back = nocs_from_png_values(png);
    for (size_t p = 0; p < m.nocs.size(); ++p) {
        // (0,0,0), invisible and NaN pixels all read as "none".
        const bool stored =
            expected_value(m, p, 0) | expected_value(m, p, 1) | expected_value(m, p, 2);
        EXPECT_EQ(bool(back.visible[p]), stored) << p;
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(back.nocs[p][c], float(png.pixels[3 * p + c] / 65535.0));
        if (stored && p != 4 && p != 5) {  // 4 is clamped, 5 is NaN
            EXPECT_NEAR((back.nocs[p] - m.nocs[p]).norm(), 0, 0.5 / 65535 * std::sqrt(3) + 1e-7);
        }
    }
}

TEST(NocsPng, WrongShapesAreErrorsNamingTheFile) {
    TempDir dir;
    DepthImage depth;
    depth.width = 2;
    depth.height = 2;
    depth.pixels = {1, 2, 3, 4};
    write_depth_png(dir / "depth.png", depth);
    try {
        read_nocs_png(dir / "depth.png");
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "depth.png");
        EXPECT_NE(e.reason().find("channels"), std::string::npos) << e.reason();
    }
    write_nocs_png(dir / "n.png", sample_map());
    const std::string bytes = get_file(dir / "n.png");
    put_file(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
    EXPECT_THROW(read_nocs_png(dir / "cut.png"), Error);
    EXPECT_THROW(read_nocs_png(dir / "missing.png"), Error);

    NocsMap bad = sample_map();
    bad.visible.pop_back();
    EXPECT_THROW(write_nocs_png(dir / "bad.png", bad), Error);
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
}

TEST(NocsExr, RoundTripIsExactAndNanFree) {
    TempDir dir;
    const NocsMap m = sample_map();
    write_nocs_exr(dir / "000000.exr", m);
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"000000.exr"});

    // Read with OIIO directly: float32 RGB, zeros where none, no NaN anywhere.
    auto in = OIIO::ImageInput::open(dir / "000000.exr");
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(in->spec().nchannels, 3);
    std::vector<float> raw(4 * 3 * 3);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, raw.data()));
    in->close();
    for (float v : raw) EXPECT_TRUE(std::isfinite(v));

    const NocsMap back = read_nocs_exr(dir / "000000.exr");
    ASSERT_EQ(back.width, 4);
    ASSERT_EQ(back.height, 3);
    for (size_t p = 0; p < m.nocs.size(); ++p) {
        const bool finite = m.nocs[p].allFinite();
        for (int c = 0; c < 3; ++c) {
            const float want =
                m.visible[p] && finite ? std::min(1.0f, std::max(0.0f, m.nocs[p][c])) : 0.0f;
            EXPECT_EQ(back.nocs[p][c], want) << p << " " << c;  // bit-exact
        }
        EXPECT_EQ(bool(back.visible[p]),
                  m.visible[p] && finite && m.nocs[p] != Eigen::Vector3f::Zero())
            << p;
    }
}

}  // namespace
}  // namespace ov9d
