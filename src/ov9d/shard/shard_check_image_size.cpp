// An image's size from its first bytes, without decoding it: checking a shard should cost reading
// it, not decoding every image in it.
#include <cstdint>

#include "ov9d/shard/shard_check_detail.h"

namespace ov9d::shard_check_detail {
namespace {

unsigned byte_at(const std::string& bytes, size_t i) {
    return static_cast<unsigned char>(bytes[i]);
}

std::uint32_t big_endian(const std::string& bytes, size_t at, int count) {
    std::uint32_t v = 0;
    for (int i = 0; i < count; ++i) v = (v << 8) | byte_at(bytes, at + size_t(i));
    return v;
}

// PNG: the signature, then the IHDR chunk (length, "IHDR", width, height, …).
bool png_size(const std::string& bytes, int* width, int* height) {
    static const char kSignature[] = "\x89PNG\r\n\x1a\n";
    if (bytes.size() < 24 || bytes.compare(0, 8, kSignature, 8) != 0 ||
        bytes.compare(12, 4, "IHDR") != 0)
        return false;
    const std::uint32_t w = big_endian(bytes, 16, 4), h = big_endian(bytes, 20, 4);
    if (w > 0x7fffffffu || h > 0x7fffffffu) return false;  // PNG's own limit is 2^31 - 1
    *width = int(w);
    *height = int(h);
    return true;
}

// SOF0 … SOF15 carry the frame size; C4 (DHT), C8 (JPG) and CC (DAC) share the range but not
// the layout.
bool is_start_of_frame(unsigned marker) {
    return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

// JPEG: markers from SOI until the first start of frame (precision, height, width, …).
bool jpeg_size(const std::string& bytes, int* width, int* height) {
    if (bytes.size() < 4 || byte_at(bytes, 0) != 0xFF || byte_at(bytes, 1) != 0xD8) return false;
    size_t pos = 2;
    while (pos < bytes.size()) {
        if (byte_at(bytes, pos) != 0xFF) return false;
        while (pos < bytes.size() && byte_at(bytes, pos) == 0xFF) ++pos;  // fill bytes
        if (pos >= bytes.size()) return false;
        const unsigned marker = byte_at(bytes, pos++);
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) continue;  // no length
        if (marker == 0xD9 || marker == 0xDA) return false;  // end or scan before any frame
        if (pos + 2 > bytes.size()) return false;
        const std::uint32_t length = big_endian(bytes, pos, 2);
        if (length < 2) return false;
        if (is_start_of_frame(marker)) {
            if (length < 7 || pos + 7 > bytes.size()) return false;
            *height = int(big_endian(bytes, pos + 3, 2));
            *width = int(big_endian(bytes, pos + 5, 2));
            return true;
        }
        pos += length;
    }
    return false;
}

}  // namespace

std::string image_header_size(const std::string& bytes, int* width, int* height) {
    if (png_size(bytes, width, height)) return "png";
    if (jpeg_size(bytes, width, height)) return "jpeg";
    return "";
}

}  // namespace ov9d::shard_check_detail
