#include "ov9d/io/image_file.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <memory>
#include <string_view>
#include <vector>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"

namespace ov9d {

namespace {

// A decoded image above this is a corrupt or hostile header, not a frame.
constexpr size_t kMaxPixels = size_t(1) << 28;

// OIIO's messages can span lines; the CLI prints errors as one line.
std::string one_line(std::string message) {
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
    for (size_t at; (at = message.find('\n')) != std::string::npos;) message.replace(at, 1, "; ");
    return message.empty() ? "unknown error" : message;
}

std::uint32_t big_endian_u32(const std::string& bytes, size_t at) {
    std::uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
}

// A PNG must run whole up to its IEND chunk. libpng's error path in OIIO 2.4 leaks, prints to
// stderr and may decode a cut-off file anyway, so truncation is caught before decoding.
void check_png_complete(const std::string& bytes, const std::string& path,
                        const std::string& what) {
    static const char kSignature[] = "\x89PNG\r\n\x1a\n";
    if (bytes.size() < 8 || bytes.compare(0, 8, kSignature, 8) != 0)
        throw Error(path,
                    "cannot read " + what + ": not a PNG file" + (bytes.empty() ? " (empty)" : ""));
    for (size_t at = 8;;) {
        // Every chunk is a 4-byte length, a 4-byte type, the data and a 4-byte CRC.
        if (bytes.size() - at < 12)
            throw Error(path, "cannot read " + what + ": truncated PNG (" +
                                  std::to_string(bytes.size()) + " bytes, no IEND chunk)");
        const std::uint32_t length = big_endian_u32(bytes, at);
        const std::string type = bytes.substr(at + 4, 4);
        if (length > 0x7FFFFFFFu || bytes.size() - at - 12 < size_t(length))
            throw Error(path, "cannot read " + what + ": truncated PNG (chunk " + type +
                                  " at byte " + std::to_string(at) + " needs " +
                                  std::to_string(size_t(length) + 12) + " bytes, " +
                                  std::to_string(bytes.size() - at) + " left)");
        at += 12 + size_t(length);
        if (type == "IEND") return;
    }
}

}  // namespace

// Encodes in memory; `configure` adds the writer's attributes to the spec.
template <typename T, typename Configure>
std::string encode_with(const Image<T>& image, const char* format, const std::string& what,
                        const std::string& source, const Configure& configure) {
    const OIIO::TypeDesc type = OIIO::BaseTypeFromC<T>::value;
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0 ||
        image.pixels.size() != size_t(image.width) * image.height * image.channels)
        throw Error(source, "cannot write " + what + ": the image is " +
                                std::to_string(image.width) + "×" + std::to_string(image.height) +
                                "×" + std::to_string(image.channels) + " with " +
                                std::to_string(image.pixels.size()) + " values");
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format);
    if (!out) throw Error(source, "cannot write " + what + ": " + one_line(OIIO::geterror()));
    if (!out->supports("ioproxy"))
        throw Error(source, std::string("cannot encode ") + format + " in memory");
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    configure(spec);
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    // OIIO picks nothing from the name when the format is given; it only appears in messages.
    bool ok = out->set_ioproxy(&memory) && out->open(source.empty() ? "image" : source, spec) &&
              out->write_image(type, image.pixels.data());
    ok = out->close() && ok;
    if (!ok) throw Error(source, "cannot write " + what + ": " + one_line(out->geterror()));
    return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

template <typename T>
std::string encode_image(const Image<T>& image, const char* format, const std::string& compression,
                         const std::string& what, const std::string& source) {
    return encode_with(image, format, what, source, [&](OIIO::ImageSpec& spec) {
        if (!compression.empty()) spec.attribute("Compression", compression);
    });
}

template <typename T>
std::string encode_png_fast(const Image<T>& image, const std::string& what,
                            const std::string& source) {
    return encode_with(image, "png", what, source, [](OIIO::ImageSpec& spec) {
        spec.attribute("png:compressionLevel", 1);
        spec.attribute("png:filter", 16);  // PNG_FILTER_SUB alone: no per-row filter search
    });
}

template <typename T>
void write_image_file(const std::string& path, const Image<T>& image, const char* format,
                      const std::string& compression, const std::string& what) {
    // Encoded in memory, then written by write_file_atomic, which checks every write: OIIO
    // 2.4's file writers report success on a full disk (or past RLIMIT_FSIZE) and would leave a
    // truncated image in place. Every format ov9d writes (PNG, JPEG, OpenEXR) has I/O proxies.
    write_file_atomic(path, encode_image(image, format, compression, what, path));
}

template <typename T>
Image<T> decode_image(const std::string& bytes, const char* format, int channels,
                      const std::string& what, const std::string& source) {
    const OIIO::TypeDesc type = OIIO::BaseTypeFromC<T>::value;
    if (std::string(format) == "png") check_png_complete(bytes, source, what);

    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create(format);
    if (!in) throw Error(source, "cannot read " + what + ": " + one_line(OIIO::geterror()));
    in->set_ioproxy(&memory);
    OIIO::ImageSpec spec;
    if (!in->open(source.empty() ? "image" : source, spec))
        throw Error(source, "cannot read " + what + ": " + one_line(in->geterror()));
    if (spec.nchannels != channels)
        throw Error(source, what + " has " + std::to_string(spec.nchannels) +
                                " channels, expected " + std::to_string(channels));
    if (spec.format != type)
        throw Error(source,
                    what + " has " + spec.format.c_str() + " pixels, expected " + type.c_str());
    if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1 ||
        size_t(spec.width) * size_t(spec.height) > kMaxPixels)
        throw Error(source, what + " has an unsupported size " + std::to_string(spec.width) + "×" +
                                std::to_string(spec.height));

    Image<T> image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = channels;
    image.pixels.resize(size_t(spec.width) * spec.height * channels);
    if (!in->read_image(0, 0, 0, channels, type, image.pixels.data())) {
        const std::string message = one_line(in->geterror());
        throw Error(source, "cannot decode " + what + " (corrupt?): " + message);
    }
    in->close();
    return image;
}

template <typename T>
Image<T> read_image_file(const std::string& path, const char* format, int channels,
                         const std::string& what) {
    // Decoding from memory: the file is read once, whole, and a PNG checked complete first.
    return decode_image<T>(read_file(path), format, channels, what, path);
}

#define OV9D_IMAGE_FILE(T)                                                                      \
    template void write_image_file<T>(const std::string&, const Image<T>&, const char*,         \
                                      const std::string&, const std::string&);                  \
    template Image<T> read_image_file<T>(const std::string&, const char*, int,                  \
                                         const std::string&);                                   \
    template std::string encode_image<T>(const Image<T>&, const char*, const std::string&,      \
                                         const std::string&, const std::string&);               \
    template Image<T> decode_image<T>(const std::string&, const char*, int, const std::string&, \
                                      const std::string&);                                      \
    template std::string encode_png_fast<T>(const Image<T>&, const std::string&,                \
                                            const std::string&);
OV9D_IMAGE_FILE(std::uint8_t)
OV9D_IMAGE_FILE(std::uint16_t)
OV9D_IMAGE_FILE(float)
#undef OV9D_IMAGE_FILE

}  // namespace ov9d
