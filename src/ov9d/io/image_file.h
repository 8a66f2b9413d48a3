// Whole images through OpenImageIO for writers of one image kind each (NOCS maps, RGB,
// previews): atomic writes in a named format, and reads that check what they decode.
#pragma once

#include <cstdint>
#include <string>

#include "ov9d/io/bop_images.h"

namespace ov9d {

// Writes `image` to `path` atomically (a temporary with the same extension, then rename) in
// OpenImageIO's `format` ("png", "jpeg", "openexr"); the format is named, never guessed from the
// file name. `compression`, when not empty, is the "Compression" attribute ("jpeg:95", "zip").
// `what` names the image in messages ("NOCS PNG"). Throws ov9d::Error naming `path`.
// Instantiated for std::uint8_t, std::uint16_t and float.
template <typename T>
void write_image_file(const std::string& path, const Image<T>& image, const char* format,
                      const std::string& compression, const std::string& what);

// Decodes `path` as `format`, which must hold exactly `channels` channels of T itself (an 8-bit
// file is not silently widened to 16 bits). Throws ov9d::Error naming `path` if it is missing,
// truncated (PNG), of another shape or pixel type, or unreasonably large.
template <typename T>
Image<T> read_image_file(const std::string& path, const char* format, int channels,
                         const std::string& what);

// The same in memory: encode_image gives the file's bytes, decode_image reads them (as
// read_image_file does, truncated PNGs included); `source` names the image in messages.
template <typename T>
std::string encode_image(const Image<T>& image, const char* format, const std::string& compression,
                         const std::string& what, const std::string& source);
// A lossless PNG for data written once and read by a loader (shard crops): zlib level 1 and the
// Sub filter, about 4× faster to encode than the default and about a fifth larger. (OIIO 2.4's
// PNG writer ignores the "Compression" attribute encode_image sets.)
template <typename T>
std::string encode_png_fast(const Image<T>& image, const std::string& what,
                            const std::string& source);
template <typename T>
Image<T> decode_image(const std::string& bytes, const char* format, int channels,
                      const std::string& what, const std::string& source);

}  // namespace ov9d
