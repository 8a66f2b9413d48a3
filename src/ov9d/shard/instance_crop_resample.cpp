// The instance crop's resampling. Where each output column and row samples the source is
// worked out once per axis (the window is axis-aligned and square), so the per-pixel work is a
// few integer multiply-adds and no division. Bilinear runs in two passes, horizontal per source
// row and vertical per output row, on the same integer products as the direct formula.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "ov9d/core/error.h"
#include "ov9d/shard/instance_crop.h"

namespace ov9d {

namespace {

constexpr int kWeightBits = 11;  // 255 × two weights multiplied (2²²) stays below 2³¹
constexpr int kWeightOne = 1 << kWeightBits;
constexpr int kRoundHalf = 1 << (2 * kWeightBits - 1);

// Zero outside the image, edge-clamped inside it: the source's pixels cover [0, width), so a
// point within that extent has a value (its pixel's) even where it lies past the outermost
// pixel centre, and blending it with zeros there would draw a dark half-pixel seam on every
// crop that touches a border; past the extent there is no data, and 0 is what depth, masks and
// NOCS mean by "nothing", so colour and ground truth go blank on exactly the same pixels.
struct BilinearTap {
    bool inside = false;
    int lo = 0, hi = 0;  // offsets of the two source pixels, in elements (index × channels)
    int weight_hi = 0;   // hi's share, in 1/kWeightOne; lo's is the rest
};

// Where the centre of output pixel i lies on a source axis, step = side / out_size: one
// multiplication, the same for every resampler, so they agree on which pixels are outside.
double sample_position(double origin, double step, int i) {
    return origin + (i + 0.5) * step;
}

std::vector<BilinearTap> bilinear_taps(double origin, double step, int count, int extent,
                                       int stride) {
    std::vector<BilinearTap> taps(count);
    for (int i = 0; i < count; ++i) {
        const double p = sample_position(origin, step, i);
        if (!(p >= 0 && p < extent)) continue;
        const double s = p - 0.5;  // in units where pixel centres are the integers
        const double below = std::floor(s);
        const int centre = static_cast<int>(below);  // −1 … extent − 1
        BilinearTap& tap = taps[i];
        tap.inside = true;
        tap.lo = std::max(centre, 0) * stride;
        tap.hi = std::min(centre + 1, extent - 1) * stride;
        tap.weight_hi = static_cast<int>(std::lround((s - below) * kWeightOne));
    }
    return taps;
}

// The source pixel index holding each output sample on one axis, or −1 outside the image.
std::vector<int> nearest_taps(double origin, double step, int count, int extent) {
    std::vector<int> taps(count, -1);
    for (int i = 0; i < count; ++i) {
        const double p = sample_position(origin, step, i);
        if (p >= 0 && p < extent) taps[i] = static_cast<int>(std::floor(p));
    }
    return taps;
}

template <typename T>
void check_crop_input(const Image<T>& src, const CropBox& box, int out_size) {
    if (out_size <= 0) throw Error("", "a crop needs a positive output size");
    if (!(std::isfinite(box.x0) && std::isfinite(box.y0) && std::isfinite(box.side) &&
          box.side > 0))
        throw Error("", "a crop box needs a finite corner and a positive side");
    if (src.width < 0 || src.height < 0 || src.channels < 1 ||
        src.pixels.size() != size_t(src.width) * src.height * src.channels)
        throw Error("", "an image of " + std::to_string(src.width) + " × " +
                            std::to_string(src.height) + " × " + std::to_string(src.channels) +
                            " holds " + std::to_string(src.pixels.size()) + " values");
}

template <typename T>
Image<T> blank_crop(const Image<T>& src, int out_size) {
    Image<T> out;
    out.width = out.height = out_size;
    out.channels = src.channels;
    out.pixels.assign(size_t(out_size) * out_size * src.channels, T(0));
    return out;
}

// The output columns that sample inside the image: one run, since positions increase with i.
struct ColumnSpan {
    int begin = 0, end = 0;
};

ColumnSpan inside_span(const std::vector<BilinearTap>& columns) {
    ColumnSpan span;
    while (span.begin < int(columns.size()) && !columns[span.begin].inside) ++span.begin;
    span.end = span.begin;
    while (span.end < int(columns.size()) && columns[span.end].inside) ++span.end;
    return span;
}

// A source row filtered horizontally, in 1/kWeightOne. `Channels` > 0 fixes the channel count
// at compile time so the inner loop unrolls; 0 reads it from `channels`.
template <int Channels>
void filter_row(const std::uint8_t* row, const std::vector<BilinearTap>& columns, ColumnSpan span,
                int channels, int* out) {
    const int c_count = Channels > 0 ? Channels : channels;
    out += size_t(span.begin) * c_count;
    for (int i = span.begin; i < span.end; ++i, out += c_count) {
        const BilinearTap& tap = columns[i];
        const int weight_lo = kWeightOne - tap.weight_hi;
        for (int c = 0; c < c_count; ++c)
            out[c] = row[tap.lo + c] * weight_lo + row[tap.hi + c] * tap.weight_hi;
    }
}

// The two most recent filtered source rows: when the crop magnifies, consecutive output rows
// share source rows, so each is filtered once.
struct FilteredRows {
    const Image<std::uint8_t>* src = nullptr;
    const std::vector<BilinearTap>* columns = nullptr;
    ColumnSpan span;
    int source_row[2] = {-1, -1};
    std::vector<int> values[2];
};

void filter_into(FilteredRows& rows, int slot, int y) {
    const Image<std::uint8_t>& src = *rows.src;
    const std::uint8_t* row = src.pixels.data() + size_t(y) * src.width * src.channels;
    int* out = rows.values[slot].data();
    switch (src.channels) {
        case 1:
            filter_row<1>(row, *rows.columns, rows.span, 1, out);
            break;
        case 3:
            filter_row<3>(row, *rows.columns, rows.span, 3, out);
            break;
        case 4:
            filter_row<4>(row, *rows.columns, rows.span, 4, out);
            break;
        default:
            filter_row<0>(row, *rows.columns, rows.span, src.channels, out);
    }
    rows.source_row[slot] = y;
}

int slot_of(const FilteredRows& rows, int y) {
    return rows.source_row[0] == y ? 0 : rows.source_row[1] == y ? 1 : -1;
}

// Filtered source rows lo and hi (the same slot when lo == hi).
std::pair<const int*, const int*> filtered_pair(FilteredRows& rows, int lo, int hi) {
    int slot_lo = slot_of(rows, lo);
    if (slot_lo < 0) {
        slot_lo = slot_of(rows, hi) == 0 ? 1 : 0;
        filter_into(rows, slot_lo, lo);
    }
    int slot_hi = slot_of(rows, hi);
    if (slot_hi < 0) {
        slot_hi = 1 - slot_lo;
        filter_into(rows, slot_hi, hi);
    }
    return {rows.values[slot_lo].data(), rows.values[slot_hi].data()};
}

// Blends two filtered rows into `count` output values: contiguous, so it vectorises.
void blend_rows(const int* top, const int* bottom, int weight_bottom, int count,
                std::uint8_t* out) {
    const int weight_top = kWeightOne - weight_bottom;
    for (int n = 0; n < count; ++n)
        out[n] = static_cast<std::uint8_t>(
            (top[n] * weight_top + bottom[n] * weight_bottom + kRoundHalf) >> (2 * kWeightBits));
}

template <typename T>
Image<T> crop_nearest_any(const Image<T>& src, const CropBox& box, int out_size) {
    check_crop_input(src, box, out_size);
    Image<T> out = blank_crop(src, out_size);
    const double step = box.side / out_size;
    const std::vector<int> columns = nearest_taps(box.x0, step, out_size, src.width);
    const std::vector<int> rows = nearest_taps(box.y0, step, out_size, src.height);
    const int channels = src.channels;
    for (int j = 0; j < out_size; ++j) {
        if (rows[j] < 0) continue;
        const T* row = src.pixels.data() + size_t(rows[j]) * src.width * channels;
        T* dst = out.pixels.data() + size_t(j) * out_size * channels;
        for (int i = 0; i < out_size; ++i, dst += channels) {
            if (columns[i] < 0) continue;
            const T* from = row + size_t(columns[i]) * channels;
            for (int c = 0; c < channels; ++c) dst[c] = from[c];
        }
    }
    return out;
}

}  // namespace

Image<std::uint8_t> crop_bilinear(const Image<std::uint8_t>& src, const CropBox& box,
                                  int out_size) {
    check_crop_input(src, box, out_size);
    Image<std::uint8_t> out = blank_crop(src, out_size);
    const double step = box.side / out_size;
    const int channels = src.channels;
    const std::vector<BilinearTap> columns =
        bilinear_taps(box.x0, step, out_size, src.width, channels);
    const std::vector<BilinearTap> rows = bilinear_taps(box.y0, step, out_size, src.height, 1);
    FilteredRows filtered;
    filtered.src = &src;
    filtered.columns = &columns;
    filtered.span = inside_span(columns);
    for (std::vector<int>& values : filtered.values) values.assign(size_t(out_size) * channels, 0);
    const size_t first = size_t(filtered.span.begin) * channels;
    const int count = (filtered.span.end - filtered.span.begin) * channels;
    for (int j = 0; j < out_size; ++j) {
        const BilinearTap& row = rows[j];
        if (!row.inside || count == 0) continue;
        const auto [top, bottom] = filtered_pair(filtered, row.lo, row.hi);
        blend_rows(top + first, bottom + first, row.weight_hi, count,
                   out.pixels.data() + size_t(j) * out_size * channels + first);
    }
    return out;
}

Image<std::uint16_t> crop_nearest(const Image<std::uint16_t>& src, const CropBox& box,
                                  int out_size) {
    return crop_nearest_any(src, box, out_size);
}

Image<std::uint8_t> crop_nearest(const Image<std::uint8_t>& src, const CropBox& box, int out_size) {
    return crop_nearest_any(src, box, out_size);
}

}  // namespace ov9d
