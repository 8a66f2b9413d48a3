// Counts and boxes of pixel sets (a mask, a mask minus another, mask ∩ depth), with the first
// pixel found so a finding can point at one. Boxes are bop_toolkit's calc_2d_bbox:
// [x, y, max x − min x, max y − min y], [-1, -1, -1, -1] when empty.
#pragma once

#include <algorithm>
#include <array>
#include <climits>
#include <string>

namespace ov9d::check_detail {

struct PixelSet {
    int count = 0;
    int first_x = -1, first_y = -1;  // row-major first
    int min_x = INT_MAX, min_y = INT_MAX, max_x = INT_MIN, max_y = INT_MIN;

    void add(int x, int y) {
        if (count++ == 0) first_x = x, first_y = y;
        min_x = std::min(min_x, x);
        min_y = std::min(min_y, y);
        max_x = std::max(max_x, x);
        max_y = std::max(max_y, y);
    }
    std::array<int, 4> box() const {
        if (count == 0) return {-1, -1, -1, -1};
        return {min_x, min_y, max_x - min_x, max_y - min_y};
    }
    // "(12, 7)": where the first pixel is.
    std::string first() const {
        return "(" + std::to_string(first_x) + ", " + std::to_string(first_y) + ")";
    }
};

// Pixels (x, y) of a w×h image for which in(x, y) holds.
template <typename Predicate>
PixelSet pixel_set(int width, int height, Predicate in) {
    PixelSet set;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (in(x, y)) set.add(x, y);
    return set;
}

inline std::string box_string(const std::array<int, 4>& b) {
    return "[" + std::to_string(b[0]) + ", " + std::to_string(b[1]) + ", " + std::to_string(b[2]) +
           ", " + std::to_string(b[3]) + "]";
}

}  // namespace ov9d::check_detail
