#include "ov9d/shard/mask_rle.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "ov9d/core/error.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

namespace {

// Runs of alternating values, unset first.
class RunBuilder {
  public:
    explicit RunBuilder(std::vector<std::uint32_t>* counts) : counts_(counts) {}
    void add(bool set, std::uint64_t n) {
        if (n == 0) return;
        if (set != value_) {
            counts_->push_back(std::uint32_t(run_));  // a leading 0 when the first pixel is set
            value_ = set;
            run_ = 0;
        }
        run_ += n;
    }
    void finish() { counts_->push_back(std::uint32_t(run_)); }

  private:
    std::vector<std::uint32_t>* counts_;
    bool value_ = false;
    std::uint64_t run_ = 0;
};

// The first and last set pixel of a row, or false when it has none; 8 bytes at a time, since
// most of a mask's rows and columns are empty.
bool row_extent(const std::uint8_t* row, int width, int* first, int* last) {
    int x = 0;
    for (; x + 8 <= width; x += 8) {
        std::uint64_t word;
        std::memcpy(&word, row + x, 8);
        if (word) break;
    }
    while (x < width && !row[x]) ++x;
    if (x == width) return false;
    *first = x;
    int end = width - 1;
    while (!row[end]) --end;
    *last = end;
    return true;
}

}  // namespace

MaskRle encode_mask_rle(const MaskImage& mask) {
    MaskRle rle{mask.height, mask.width, {}};
    const int w = mask.width, h = mask.height;
    if (w <= 0 || h <= 0) return rle;
    // Column-major runs, walked only over the box that holds set pixels: outside it every
    // column (or column part) is one stretch of unset pixels.
    int x0 = w, x1 = -1, y0 = h, y1 = -1;
    for (int y = 0; y < h; ++y) {
        int first = 0, last = 0;
        if (!row_extent(mask.pixels.data() + size_t(y) * w, w, &first, &last)) continue;
        x0 = std::min(x0, first);
        x1 = std::max(x1, last);
        y0 = std::min(y0, y);
        y1 = y;
    }
    RunBuilder runs(&rle.counts);
    if (x1 < 0) {
        runs.add(false, std::uint64_t(w) * h);
        runs.finish();
        return rle;
    }
    runs.add(false, std::uint64_t(x0) * h);
    for (int x = x0; x <= x1; ++x) {
        runs.add(false, std::uint64_t(y0));
        for (int y = y0; y <= y1; ++y) runs.add(mask.at(x, y, 0) != 0, 1);
        runs.add(false, std::uint64_t(h - 1 - y1));
    }
    runs.add(false, std::uint64_t(w - 1 - x1) * h);
    runs.finish();
    return rle;
}

MaskImage decode_mask_rle(const MaskRle& rle, const std::string& source) {
    if (rle.height < 0 || rle.width < 0) throw Error(source, "mask size must not be negative");
    MaskImage mask;
    mask.width = rle.width;
    mask.height = rle.height;
    const std::uint64_t total = std::uint64_t(rle.width) * std::uint64_t(rle.height);
    std::uint64_t sum = 0;
    for (std::uint32_t c : rle.counts) sum += c;
    if (sum != total)
        throw Error(source, "RLE counts add up to " + std::to_string(sum) + " pixels, its size " +
                                std::to_string(rle.height) + " x " + std::to_string(rle.width) +
                                " has " + std::to_string(total));
    mask.pixels.assign(total, 0);
    std::uint64_t index = 0;
    for (size_t i = 0; i < rle.counts.size(); ++i) {
        const std::uint8_t value = (i % 2 == 1) ? 255 : 0;
        for (std::uint32_t k = 0; k < rle.counts[i]; ++k, ++index) {
            if (value == 0) continue;
            // Column-major index → the row-major image.
            const std::uint64_t x = index / std::uint64_t(rle.height);
            const std::uint64_t y = index % std::uint64_t(rle.height);
            mask.pixels[y * std::uint64_t(rle.width) + x] = value;
        }
    }
    return mask;
}

Json to_json(const MaskRle& rle) {
    return Json{{"counts", rle.counts}, {"size", {rle.height, rle.width}}};
}

MaskRle mask_rle_from_json(const Json& json, const std::string& source) {
    JsonReader reader(json, source);
    reader.expect_object();
    const std::vector<int> size = reader.integers("size", 2);
    if (size[0] < 0 || size[1] < 0 || size[0] > (1 << 20) || size[1] > (1 << 20))
        reader.fail("size", "must be [height, width], each in 0 … 2^20");
    const Json& counts = reader.at("counts");
    if (counts.is_string())
        reader.fail("counts",
                    "is a compressed RLE string; bop_toolkit writes a list of run "
                    "lengths");
    if (!counts.is_array()) reader.fail("counts", "must be a list of run lengths");
    MaskRle rle{size[0], size[1], {}};
    rle.counts.reserve(counts.size());
    for (const Json& c : counts) {
        if (!c.is_number_unsigned() || c.get<std::uint64_t>() > UINT32_MAX)
            reader.fail("counts", "must hold non-negative integers below 2^32");
        rle.counts.push_back(c.get<std::uint32_t>());
    }
    reader.finish();
    return rle;
}

}  // namespace ov9d
