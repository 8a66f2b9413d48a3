#include "ov9d/io/rgb_image.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/io/image_file.h"

namespace ov9d {

namespace {

// JPEG quality of the colour images: BOP's PBR renders and OO3D-9D use 95, visually lossless.
constexpr const char* kJpegCompression = "jpeg:95";

}  // namespace

RgbFormat parse_rgb_format(const std::string& name) {
    if (name == "png") return RgbFormat::Png;
    if (name == "jpg" || name == "jpeg") return RgbFormat::Jpeg;
    throw Error("", "unknown RGB image format \"" + name + "\" (expected png or jpg)");
}

const char* rgb_extension(RgbFormat format) {
    return format == RgbFormat::Png ? ".png" : ".jpg";
}

RgbFormat rgb_format_of_path(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".png") return RgbFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg") return RgbFormat::Jpeg;
    throw Error(path, "RGB images are .png, .jpg or .jpeg files");
}

void write_rgb_image(const std::string& path, const Rgb8Image& rgb) {
    if (rgb.channels != 3) throw Error(path, "cannot write RGB image: it is not 3-channel");
    if (rgb_format_of_path(path) == RgbFormat::Png)
        write_image_file(path, rgb, "png", "", "RGB PNG");
    else
        write_image_file(path, rgb, "jpeg", kJpegCompression, "RGB JPEG");
}

Rgb8Image read_rgb_image(const std::string& path) {
    if (rgb_format_of_path(path) == RgbFormat::Png)
        return read_image_file<std::uint8_t>(path, "png", 3, "RGB PNG");
    return read_image_file<std::uint8_t>(path, "jpeg", 3, "RGB JPEG");
}

}  // namespace ov9d
