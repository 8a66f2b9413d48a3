// COCO's uncompressed run-length encoding of a binary mask, as bop_toolkit's
// `pycoco_utils.binary_mask_to_rle` writes it into BOP-webdataset's mask.json: pixels in
// column-major (Fortran) order, run lengths alternating unset and set starting with unset (so
// a mask whose first pixel is set starts with a 0), and size [height, width].
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"

namespace ov9d {

struct MaskRle {
    int height = 0, width = 0;
    std::vector<std::uint32_t> counts;
};

MaskRle encode_mask_rle(const MaskImage& mask);  // nonzero pixels are set
// Throws ov9d::Error (file `source`) when the counts do not add up to height × width.
MaskImage decode_mask_rle(const MaskRle& rle, const std::string& source);

// {"counts": [...], "size": [height, width]}, and back (validated, errors name `source`).
Json to_json(const MaskRle& rle);
MaskRle mask_rle_from_json(const Json& json, const std::string& source);

}  // namespace ov9d
