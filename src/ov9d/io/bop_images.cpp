#include "ov9d/io/bop_images.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"

namespace ov9d {

namespace {

// A decoded image above this is a corrupt or hostile header, not a BOP frame; refusing it
// keeps a bad file from asking for gigabytes.
constexpr size_t kMaxPixels = size_t(1) << 28;

// OIIO's messages can span lines; the CLI prints errors as one line.
std::string one_line(std::string message) {
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
    for (size_t at; (at = message.find('\n')) != std::string::npos;) message.replace(at, 1, "; ");
    return message.empty() ? "unknown error" : message;
}

template <typename T>
void write_png(const std::string& path, const Image<T>& image, OIIO::TypeDesc type,
               const char* what) {
    if (image.width <= 0 || image.height <= 0 || image.channels != 1 ||
        image.pixels.size() != size_t(image.width) * size_t(image.height))
        throw Error(path, std::string("cannot write ") + what + ": the image is " +
                              std::to_string(image.width) + "×" + std::to_string(image.height) +
                              "×" + std::to_string(image.channels) + " with " +
                              std::to_string(image.pixels.size()) +
                              " values, expected one channel and width×height values");

    const std::string temp = temp_path_for(path);
    // PNG whatever the target is called: the temporary's name does not decide the format.
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
    if (!out)
        throw Error(path, std::string("cannot write ") + what + ": " + one_line(OIIO::geterror()));
    const OIIO::ImageSpec spec(image.width, image.height, 1, type);
    bool ok = out->open(temp, spec) && out->write_image(type, image.pixels.data());
    ok = out->close() && ok;
    if (!ok) {
        const std::string message = one_line(out->geterror());
        discard_temp_file(temp);
        throw Error(path, std::string("cannot write ") + what + ": " + message);
    }
    commit_temp_file(temp, path);
}

std::uint32_t big_endian_u32(const std::string& bytes, size_t at) {
    std::uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
}

// Walks the PNG chunks up to IEND. A cut-off file is caught here rather than by libpng, whose
// error path in OIIO 2.4 leaks, prints to stderr and, when only the end is missing, decodes
// the file anyway.
void check_png_chunks(const std::string& bytes, const std::string& path, const std::string& what) {
    static const char kSignature[] = "\x89PNG\r\n\x1a\n";
    if (bytes.size() < 8 || bytes.compare(0, 8, kSignature, 8) != 0)
        throw Error(path,
                    "cannot read " + what + ": not a PNG file" + (bytes.empty() ? " (empty)" : ""));
    size_t at = 8;
    for (;;) {
        if (bytes.size() - at < 8)
            throw Error(path, "cannot read " + what + ": truncated PNG (" +
                                  std::to_string(bytes.size()) + " bytes, no IEND chunk)");
        const std::uint32_t length = big_endian_u32(bytes, at);
        const std::string type = bytes.substr(at + 4, 4);
        if (length > 0x7FFFFFFFu || bytes.size() - at - 8 < size_t(length) + 4)
            throw Error(path, "cannot read " + what + ": truncated PNG (chunk " + type +
                                  " at byte " + std::to_string(at) + " needs " +
                                  std::to_string(size_t(length) + 12) + " bytes, " +
                                  std::to_string(bytes.size() - at) + " left)");
        at += 12 + size_t(length);
        if (type == "IEND") return;
    }
}

template <typename T>
Image<T> read_png(const std::string& path, OIIO::TypeDesc type, const char* what_c) {
    const std::string what = what_c;
    const std::string bytes = read_file(path);
    check_png_chunks(bytes, path, what);

    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create("png");
    if (!in) throw Error(path, "cannot read " + what + ": " + one_line(OIIO::geterror()));
    OIIO::ImageSpec spec;
    in->set_ioproxy(&memory);
    if (!in->open(path, spec))
        throw Error(path, "cannot read " + what + ": " + one_line(in->geterror()));
    const std::string prefix = what + " ";
    if (spec.nchannels != 1)
        throw Error(path,
                    prefix + "has " + std::to_string(spec.nchannels) + " channels, expected 1");
    if (spec.format != type)
        throw Error(path,
                    prefix + "has " + spec.format.c_str() + " pixels, expected " + type.c_str());
    if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1 ||
        size_t(spec.width) * size_t(spec.height) > kMaxPixels)
        throw Error(path, prefix + "has an unsupported size " + std::to_string(spec.width) + "×" +
                              std::to_string(spec.height));

    Image<T> image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = 1;
    image.pixels.resize(size_t(spec.width) * size_t(spec.height));
    if (!in->read_image(0, 0, 0, 1, type, image.pixels.data())) {
        const std::string message = one_line(in->geterror());
        throw Error(path, "cannot decode " + prefix + "(corrupt?): " + message);
    }
    in->close();
    return image;
}

}  // namespace

void write_depth_png(const std::string& path, const DepthImage& depth) {
    write_png(path, depth, OIIO::TypeDesc::UINT16, "depth PNG");
}

DepthImage read_depth_png(const std::string& path) {
    return read_png<std::uint16_t>(path, OIIO::TypeDesc::UINT16, "depth PNG");
}

void write_mask_png(const std::string& path, const MaskImage& mask) {
    MaskImage binary = mask;
    for (std::uint8_t& v : binary.pixels) v = v ? 255 : 0;
    write_png(path, binary, OIIO::TypeDesc::UINT8, "mask PNG");
}

MaskImage read_mask_png(const std::string& path) {
    MaskImage mask = read_png<std::uint8_t>(path, OIIO::TypeDesc::UINT8, "mask PNG");
    // Other tools write 1 for set; everything downstream sees 0 or 255.
    for (std::uint8_t& v : mask.pixels) v = v ? 255 : 0;
    return mask;
}

DepthImage depth_mm_to_png(const std::vector<float>& depth_mm, int width, int height,
                           double depth_scale) {
    if (width <= 0 || height <= 0 || depth_mm.size() != size_t(width) * size_t(height))
        throw Error("", "depth image of " + std::to_string(width) + "×" + std::to_string(height) +
                            " has " + std::to_string(depth_mm.size()) + " values");
    if (!(depth_scale > 0) || !std::isfinite(depth_scale))
        throw Error("", "depth_scale must be a positive number");

    DepthImage out;
    out.width = width;
    out.height = height;
    out.pixels.resize(depth_mm.size());
    for (size_t i = 0; i < depth_mm.size(); ++i) {
        const double units = double(depth_mm[i]) / depth_scale;
        // No surface (0, a miss's infinity, NaN) is 0. Ties go to even as numpy.round, which
        // bop_toolkit's save_depth uses.
        if (!std::isfinite(units) || units <= 0) {
            out.pixels[i] = 0;
        } else {
            out.pixels[i] = std::uint16_t(std::min(std::nearbyint(units), 65535.0));
        }
    }
    return out;
}

}  // namespace ov9d
