#include "srgb8_image.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "ov9d/core/error.h"

namespace ov9d::bench {

Srgb8Image to_srgb8(const RgbImage& img) {
    return {img.width, img.height, img.srgb8()};
}

Srgb8Image read_srgb8(const std::string& path) {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path, "cannot open: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3) throw Error(path, "needs at least 3 channels");
    Srgb8Image img;
    img.width = spec.width;
    img.height = spec.height;
    img.rgb.resize(size_t(img.width) * img.height * 3);
    // Channels 0..2 only (Blender may add alpha), converted to 8 bits if stored otherwise.
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, img.rgb.data()))
        throw Error(path, "cannot read: " + in->geterror());
    return img;
}

std::string read_image_attribute(const std::string& path, const std::string& name) {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) return "";
    return in->spec().get_string_attribute(name);
}

void write_png(const std::string& path, const Srgb8Image& img) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
    const OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::UINT8);
    if (!out || !out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, img.rgb.data()))
        throw Error(path, "cannot write the image");
    out->close();
}

namespace {

// Over every pixel and channel of two images of one size, given as their values.
template <typename A, typename B>
double rmse_of(int width_a, int height_a, const std::vector<A>& a, int width_b, int height_b,
               const std::vector<B>& b) {
    if (width_a != width_b || height_a != height_b || a.size() != b.size())
        throw Error("rmse", "images differ in size");
    double sum = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        const double d = double(a[i]) - double(b[i]);
        sum += d * d;
    }
    return std::sqrt(sum / double(a.size()));
}

}  // namespace

double rmse_levels(const Srgb8Image& a, const Srgb8Image& b) {
    return rmse_of(a.width, a.height, a.rgb, b.width, b.height, b.rgb);
}

double rmse_levels(const Srgb8Image& a, const LevelImage& b) {
    return rmse_of(a.width, a.height, a.rgb, b.width, b.height, b.levels);
}

LevelImage mean_image(const Srgb8Image& a, const Srgb8Image& b) {
    if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size())
        throw Error("mean", "images differ in size");
    LevelImage m{a.width, a.height, std::vector<float>(a.rgb.size())};
    for (size_t i = 0; i < m.levels.size(); ++i)
        m.levels[i] = 0.5f * (float(a.rgb[i]) + float(b.rgb[i]));
    return m;
}

double mean_level(const Srgb8Image& img) {
    double sum = 0.0;
    for (std::uint8_t v : img.rgb) sum += v;
    return img.rgb.empty() ? 0.0 : sum / double(img.rgb.size());
}

Srgb8Image beside_with_difference(const Srgb8Image& a, const Srgb8Image& b, double gain) {
    if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size())
        throw Error("difference", "images differ in size");
    const int W = a.width, H = a.height;
    Srgb8Image out{3 * W, H, std::vector<std::uint8_t>(size_t(3 * W) * H * 3, 0)};
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t p = 3 * (size_t(y) * W + x);
            double d = 0;
            for (int c = 0; c < 3; ++c) {
                out.rgb[3 * (size_t(y) * 3 * W + x) + c] = a.rgb[p + c];
                out.rgb[3 * (size_t(y) * 3 * W + W + x) + c] = b.rgb[p + c];
                d += (double(a.rgb[p + c]) - double(b.rgb[p + c])) / 3.0;
            }
            const auto level = std::uint8_t(std::lround(std::min(255.0, std::abs(d) * gain)));
            out.rgb[3 * (size_t(y) * 3 * W + 2 * W + x) + (d > 0 ? 0 : 2)] = level;
        }
    return out;
}

}  // namespace ov9d::bench
