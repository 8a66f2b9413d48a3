// BOP's images: depth as uint16 PNG (value × depth_scale = mm, 0 = no surface) and masks as
// 8-bit PNG (0 or 255). Reads check the decoded format and name the file on failure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ov9d {

template <typename T>
struct Image {
    int width = 0;
    int height = 0;
    int channels = 1;
    std::vector<T> pixels;  // row-major, channels interleaved, row 0 at the top

    T& at(int x, int y, int c = 0) { return pixels[(size_t(y) * width + x) * channels + c]; }
    const T& at(int x, int y, int c = 0) const {
        return pixels[(size_t(y) * width + x) * channels + c];
    }
};

using DepthImage = Image<std::uint16_t>;
using MaskImage = Image<std::uint8_t>;

// BOP's file stems: "000012" for image 12, "000012_000003" for its instance (gt index) 3.
std::string bop_image_stem(int im_id);
std::string bop_instance_stem(int im_id, int gt_index);

void write_depth_png(const std::string& path, const DepthImage& depth);  // atomic
DepthImage read_depth_png(const std::string& path);                      // 1-channel 16-bit PNG

void write_mask_png(const std::string& path, const MaskImage& mask);  // atomic; nonzero → 255
MaskImage read_mask_png(const std::string& path);  // 1-channel 8-bit; nonzero counts as set
// The same from a file's bytes already read; `source` names it in messages.
MaskImage decode_mask_png(const std::string& bytes, const std::string& source);

// Converts depth in mm (0 = no surface) to BOP's uint16 values: round(mm / depth_scale),
// clamped to 65535. Ties round to even, as numpy.round in bop_toolkit's save_depth; 0, negative,
// infinite and NaN depths (no surface) give 0. Throws ov9d::Error on a size mismatch.
DepthImage depth_mm_to_png(const std::vector<float>& depth_mm, int width, int height,
                           double depth_scale);

// The depth_scale of one image (docs/conventions.md, "Depth"): `preferred` when the farthest
// depth fits the 16-bit PNG at it, else the first of 0.1, 0.2, 0.5, 1, 2, 5, 10, … above
// `preferred` that holds it, so depth never clamps. Depths that are no surface (0, infinite,
// NaN) do not count.
double depth_scale_to_fit(const std::vector<float>& depth_mm, double preferred);

}  // namespace ov9d
