#include "ov9d/io/bop_images.h"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <optional>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/grey_png.h"
#include "ov9d/io/image_file.h"

namespace ov9d {

// One channel, PNG: image_file's checked, atomic readers and writers do the work.
void write_depth_png(const std::string& path, const DepthImage& depth) {
    write_image_file(path, depth, "png", "", "depth PNG");
}

DepthImage read_depth_png(const std::string& path) {
    return read_image_file<std::uint16_t>(path, "png", 1, "depth PNG");
}

void write_mask_png(const std::string& path, const MaskImage& mask) {
    MaskImage binary = mask;
    for (std::uint8_t& v : binary.pixels) v = v ? 255 : 0;
    write_image_file(path, binary, "png", "", "mask PNG");
}

MaskImage read_mask_png(const std::string& path) {
    return decode_mask_png(read_file(path), path);
}

MaskImage decode_mask_png(const std::string& bytes, const std::string& source) {
    std::optional<MaskImage> fast = decode_grey8_png(bytes, source);
    MaskImage mask =
        fast ? std::move(*fast) : decode_image<std::uint8_t>(bytes, "png", 1, "mask PNG", source);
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

namespace {

bool fits_16_bits(double depth_mm, double depth_scale) {
    return std::nearbyint(depth_mm / depth_scale) <= 65535.0;
}

}  // namespace

double depth_scale_to_fit(const std::vector<float>& depth_mm, double preferred) {
    if (!(preferred > 0) || !std::isfinite(preferred))
        throw Error("", "depth_scale must be a positive number");
    double farthest = 0;
    for (float z : depth_mm)
        if (std::isfinite(z) && z > farthest) farthest = z;
    if (fits_16_bits(farthest, preferred)) return preferred;
    // 1, 2, 5 × 10^k, each the double nearest its decimal value (0.1 is the literal 0.1).
    for (int k = -3; k <= 30; ++k)
        for (double m : {1.0, 2.0, 5.0}) {
            const double scale = k < 0 ? m / std::pow(10.0, -k) : m * std::pow(10.0, k);
            if (scale > preferred && fits_16_bits(farthest, scale)) return scale;
        }
    throw Error("", "a depth of " + std::to_string(farthest) + " mm fits no depth_scale");
}

std::string bop_image_stem(int im_id) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d", im_id);
    return name;
}

std::string bop_instance_stem(int im_id, int gt_index) {
    return bop_image_stem(im_id) + "_" + bop_image_stem(gt_index);
}

}  // namespace ov9d
