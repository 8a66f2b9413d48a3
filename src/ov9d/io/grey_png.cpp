#include "ov9d/io/grey_png.h"

#include <libdeflate.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <set>
#include <vector>

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

constexpr size_t kMaxPixels = size_t(1) << 28;

std::uint32_t u32_at(const std::string& b, size_t at) {
    return std::uint32_t(std::uint8_t(b[at])) << 24 | std::uint32_t(std::uint8_t(b[at + 1])) << 16 |
           std::uint32_t(std::uint8_t(b[at + 2])) << 8 | std::uint32_t(std::uint8_t(b[at + 3]));
}

// Ancillary chunks that change nothing in an 8-bit grey image's values as OpenImageIO reads
// them (positions, resolution, text, time). Any other chunk sends the file to OpenImageIO.
bool harmless_chunk(const std::string& type) {
    static const std::set<std::string> kHarmless = {"oFFs", "pHYs", "tEXt", "zTXt", "iTXt", "tIME"};
    return kHarmless.count(type) > 0;
}

struct DecompressorDeleter {
    void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

int paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
}

// PNG's five row filters, one byte a pixel; `prior` is the row above (zeros for the first).
void unfilter_row(int filter, std::uint8_t* row, const std::uint8_t* prior, size_t width,
                  const std::string& source) {
    switch (filter) {
        case 0:
            return;
        case 1:
            for (size_t i = 1; i < width; ++i) row[i] = std::uint8_t(row[i] + row[i - 1]);
            return;
        case 2:
            for (size_t i = 0; i < width; ++i) row[i] = std::uint8_t(row[i] + prior[i]);
            return;
        case 3:
            row[0] = std::uint8_t(row[0] + prior[0] / 2);
            for (size_t i = 1; i < width; ++i)
                row[i] = std::uint8_t(row[i] + (int(row[i - 1]) + int(prior[i])) / 2);
            return;
        case 4:
            row[0] = std::uint8_t(row[0] + prior[0]);
            for (size_t i = 1; i < width; ++i)
                row[i] = std::uint8_t(row[i] + paeth(row[i - 1], prior[i], prior[i - 1]));
            return;
        default:
            throw Error(source, "damaged PNG: unknown row filter " + std::to_string(filter));
    }
}

}  // namespace

std::optional<MaskImage> decode_grey8_png(const std::string& bytes, const std::string& source) {
    // Signature, then IHDR first (the PNG specification requires it there).
    if (bytes.size() < 8 + 25 || bytes.compare(8 + 4, 4, "IHDR") != 0 || u32_at(bytes, 8) != 13)
        return std::nullopt;
    const size_t width = u32_at(bytes, 16), height = u32_at(bytes, 20);
    const int bit_depth = std::uint8_t(bytes[24]), colour_type = std::uint8_t(bytes[25]);
    const int compression = std::uint8_t(bytes[26]), filter_method = std::uint8_t(bytes[27]);
    const int interlace = std::uint8_t(bytes[28]);
    if (bit_depth != 8 || colour_type != 0 || compression != 0 || filter_method != 0 ||
        interlace != 0 || width == 0 || height == 0 || width * height > kMaxPixels)
        return std::nullopt;

    std::string idat;
    for (size_t at = 8;;) {
        if (bytes.size() - at < 12) return std::nullopt;  // incomplete: the caller's to report
        const size_t length = u32_at(bytes, at);
        if (length > bytes.size() - at - 12) return std::nullopt;
        const std::string type = bytes.substr(at + 4, 4);
        const std::uint32_t crc = u32_at(bytes, at + 8 + length);
        if (std::uint32_t(libdeflate_crc32(0, bytes.data() + at + 4, length + 4)) != crc)
            throw Error(source, "damaged PNG: chunk " + type + " at byte " + std::to_string(at) +
                                    " fails its CRC");
        if (type == "IDAT")
            idat.append(bytes, at + 8, length);
        else if (type == "IEND")
            break;
        else if (type != "IHDR" && !harmless_chunk(type))
            return std::nullopt;
        at += 12 + length;
    }

    const size_t stride = width + 1;  // a filter byte, then the row
    std::vector<std::uint8_t> filtered(stride * height);
    const std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> inflater(
        libdeflate_alloc_decompressor());
    if (!inflater) throw Error(source, "out of memory decoding a PNG");
    size_t inflated = 0;
    const libdeflate_result r = libdeflate_zlib_decompress(
        inflater.get(), idat.data(), idat.size(), filtered.data(), filtered.size(), &inflated);
    if (r != LIBDEFLATE_SUCCESS || inflated != filtered.size())
        throw Error(source, "damaged PNG: its image data does not inflate to " +
                                std::to_string(height) + " rows of " + std::to_string(width) +
                                " pixels");
    MaskImage image;
    image.width = int(width);
    image.height = int(height);
    image.pixels.resize(width * height);
    const std::vector<std::uint8_t> zeros(width, 0);
    for (size_t y = 0; y < height; ++y) {
        std::uint8_t* row = filtered.data() + y * stride + 1;
        const std::uint8_t* prior = y == 0 ? zeros.data() : filtered.data() + (y - 1) * stride + 1;
        unfilter_row(filtered[y * stride], row, prior, width, source);
        std::copy(row, row + width, image.pixels.data() + y * width);
    }
    return image;
}

}  // namespace ov9d
