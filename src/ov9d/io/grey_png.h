// A fast decoder for the one PNG kind BOP masks are: 8-bit greyscale, not interlaced. Masks are
// most of what `ov9d shard` and `ov9d check` read (two a visible instance), and through
// OpenImageIO and zlib one takes about 1 ms at 640×480; inflating with libdeflate and
// unfiltering here takes a fifth of that. Any other PNG (another colour type or bit depth,
// interlaced, with transparency or chunks whose meaning is not known here) is left to
// OpenImageIO, so what a file decodes to never depends on which path read it.
#pragma once

#include <optional>
#include <string>

#include "ov9d/io/bop_images.h"

namespace ov9d {

// The pixels of an 8-bit greyscale, non-interlaced PNG, or nullopt when `bytes` is another kind
// of PNG. Throws ov9d::Error naming `source` when the file is of this kind but damaged: a bad
// chunk CRC, a zlib stream that does not inflate to exactly height × (width + 1) bytes, an
// unknown row filter, a size beyond 2^28 pixels. The caller checks that the file is complete.
std::optional<MaskImage> decode_grey8_png(const std::string& bytes, const std::string& source);

}  // namespace ov9d
