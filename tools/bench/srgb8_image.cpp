#include "srgb8_image.h"

#include <OpenImageIO/imageio.h>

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

double rmse_levels(const Srgb8Image& a, const Srgb8Image& b) {
    if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size())
        throw Error("rmse", "images differ in size");
    double sum = 0.0;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        const double d = double(a.rgb[i]) - double(b.rgb[i]);
        sum += d * d;
    }
    return std::sqrt(sum / double(a.rgb.size()));
}

double mean_level(const Srgb8Image& img) {
    double sum = 0.0;
    for (std::uint8_t v : img.rgb) sum += v;
    return img.rgb.empty() ? 0.0 : sum / double(img.rgb.size());
}

}  // namespace ov9d::bench
