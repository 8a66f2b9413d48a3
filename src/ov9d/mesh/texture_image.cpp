#include "ov9d/mesh/texture_image.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/image_file.h"

namespace ov9d {

namespace {

// A texture larger than this is a broken or hostile header, not a real scan texture.
constexpr std::size_t kMaxTexels = std::size_t(1) << 28;

// OpenImageIO picks a reader by file extension, and memory has none: guess it from the magic
// bytes. TGA has no magic and is the fallback.
const char* sniff_image_extension(const unsigned char* b, std::size_t n) {
    auto starts = [&](const char* magic, std::size_t len) {
        return n >= len && std::memcmp(b, magic, len) == 0;
    };
    if (starts("\x89PNG", 4)) return "png";
    if (starts("\xFF\xD8\xFF", 3)) return "jpg";
    if (starts("BM", 2)) return "bmp";
    if (starts("GIF8", 4)) return "gif";
    if (n >= 12 && starts("RIFF", 4) && std::memcmp(b + 8, "WEBP", 4) == 0) return "webp";
    if (starts("II*\0", 4) || starts("MM\0*", 4)) return "tif";
    if (starts("\x76\x2F\x31\x01", 4)) return "exr";
    if (starts("#?", 2)) return "hdr";
    if (starts("DDS ", 4)) return "dds";
    if (starts("8BPS", 4)) return "psd";
    return "tga";
}

std::optional<Texture> decode(OIIO::ImageInput* in, const std::string& source, std::string* why) {
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
        *why = "image has no pixels";
        return std::nullopt;
    }
    Texture texture;
    texture.source = source;
    texture.width = spec.width;
    texture.height = spec.height;
    texture.channels = std::min(spec.nchannels, 4);
    const std::size_t count =
        std::size_t(texture.width) * std::size_t(texture.height) * std::size_t(texture.channels);
    if (count / std::size_t(texture.width) / std::size_t(texture.height) !=
            std::size_t(texture.channels) ||
        count > kMaxTexels) {
        *why = "image is too large (" + std::to_string(spec.width) + " x " +
               std::to_string(spec.height) + ")";
        return std::nullopt;
    }
    texture.texels.resize(count);
    if (!in->read_image(0, 0, 0, texture.channels, OIIO::TypeDesc::UINT8, texture.texels.data())) {
        *why = "cannot decode: " + in->geterror();
        return std::nullopt;
    }
    return texture;
}

}  // namespace

std::optional<Texture> read_texture_file(const std::string& path, std::string* why) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        *why = "file not found";
        return std::nullopt;
    }
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        *why = "cannot decode: " + OIIO::geterror();
        return std::nullopt;
    }
    return decode(in.get(), path, why);
}

std::optional<Texture> read_texture_memory(const void* bytes, std::size_t size,
                                           const std::string& source, std::string* why) {
    if (bytes == nullptr || size == 0) {
        *why = "image data is empty";
        return std::nullopt;
    }
    const auto* b = static_cast<const unsigned char*>(bytes);
    OIIO::Filesystem::IOMemReader proxy(b, size);
    const std::string name = std::string("embedded.") + sniff_image_extension(b, size);
    auto in = OIIO::ImageInput::open(name, nullptr, &proxy);
    if (!in) {
        *why = "cannot decode: " + OIIO::geterror();
        return std::nullopt;
    }
    return decode(in.get(), source, why);
}

void write_texture_png(const Texture& texture, const std::string& path) {
    if (texture.width <= 0 || texture.height <= 0 || texture.channels < 1 || texture.channels > 4 ||
        texture.texels.size() !=
            std::size_t(texture.width) * texture.height * std::size_t(texture.channels))
        throw Error(path, "texture '" + texture.source + "' has inconsistent dimensions");

    Image<std::uint8_t> image;
    image.width = texture.width;
    image.height = texture.height;
    image.channels = texture.channels;
    image.pixels = texture.texels;
    write_image_file(path, image, "png", "", "texture PNG");
}

std::array<std::uint8_t, 4> texel_nearest(const Texture& texture, const Eigen::Vector2f& uv) {
    std::array<std::uint8_t, 4> texel{255, 255, 255, 255};
    if (texture.width <= 0 || texture.height <= 0 || texture.texels.empty()) return texel;
    if (!std::isfinite(uv.x()) || !std::isfinite(uv.y())) return texel;
    auto wrap = [](float t, int n) {
        const double f = double(t) - std::floor(double(t));  // repeat, as glTF's default sampler
        return std::min(int(f * n), n - 1);
    };
    const int x = wrap(uv.x(), texture.width);
    const int y = wrap(uv.y(), texture.height);
    const std::size_t base =
        (std::size_t(y) * texture.width + std::size_t(x)) * std::size_t(texture.channels);
    for (int c = 0; c < texture.channels; ++c) texel[c] = texture.texels[base + c];
    return texel;
}

}  // namespace ov9d
