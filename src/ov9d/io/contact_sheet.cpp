#include "ov9d/io/contact_sheet.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/io/image_file.h"

namespace ov9d {

namespace {

constexpr int kGap = 2;
constexpr std::uint8_t kBackground = 24;

}  // namespace

Rgb8Image downscale_rgb(const Rgb8Image& image, int width) {
    if (image.width <= width || width < 1) return image;
    const double scale = double(image.width) / width;  // source pixels per output pixel
    const int height = std::max(1, int(std::lround(image.height / scale)));
    const double scale_y = double(image.height) / height;
    Rgb8Image out;
    out.width = width;
    out.height = height;
    out.channels = 3;
    out.pixels.resize(size_t(width) * height * 3);
    for (int y = 0; y < height; ++y) {
        const int y0 = int(y * scale_y), y1 = std::max(y0 + 1, int((y + 1) * scale_y));
        for (int x = 0; x < width; ++x) {
            const int x0 = int(x * scale), x1 = std::max(x0 + 1, int((x + 1) * scale));
            for (int c = 0; c < 3; ++c) {
                unsigned sum = 0, n = 0;
                for (int j = y0; j < std::min(y1, image.height); ++j)
                    for (int i = x0; i < std::min(x1, image.width); ++i, ++n)
                        sum += image.at(i, j, c);
                out.at(x, y, c) = std::uint8_t(n ? (sum + n / 2) / n : 0);
            }
        }
    }
    return out;
}

Rgb8Image make_contact_sheet(const std::vector<ContactSheetRow>& rows, int thumb_width,
                             const std::string& font_path) {
    int columns = 0, thumb_height = 0;
    std::vector<std::vector<Rgb8Image>> thumbs;
    for (const ContactSheetRow& row : rows) {
        thumbs.emplace_back();
        for (const Rgb8Image& image : row.thumbnails) {
            thumbs.back().push_back(downscale_rgb(image, thumb_width));
            thumb_height = std::max(thumb_height, thumbs.back().back().height);
        }
        columns = std::max(columns, int(row.thumbnails.size()));
    }
    if (columns == 0) throw Error("", "contact sheet: no images to show");
    const int label_width = std::max(96, thumb_width);
    const int row_height = thumb_height + kGap;
    Rgb8Image sheet;
    sheet.width = label_width + columns * (thumb_width + kGap);
    sheet.height = int(rows.size()) * row_height + kGap;
    sheet.channels = 3;
    sheet.pixels.assign(size_t(sheet.width) * sheet.height * 3, kBackground);
    for (size_t r = 0; r < rows.size(); ++r) {
        const int top = kGap + int(r) * row_height;
        for (size_t k = 0; k < thumbs[r].size(); ++k) {
            const Rgb8Image& t = thumbs[r][k];
            const int left = label_width + int(k) * (thumb_width + kGap);
            for (int y = 0; y < std::min(t.height, thumb_height); ++y)
                for (int x = 0; x < std::min(t.width, thumb_width); ++x)
                    for (int c = 0; c < 3; ++c) sheet.at(left + x, top + y, c) = t.at(x, y, c);
        }
    }
    // Labels last; a missing font only costs the labels.
    std::error_code ec;
    if (!font_path.empty() && std::filesystem::is_regular_file(font_path, ec)) {
        OIIO::ImageSpec spec(sheet.width, sheet.height, 3, OIIO::TypeDesc::UINT8);
        OIIO::ImageBuf buf(spec, sheet.pixels.data());
        const float white[3] = {1.0f, 1.0f, 1.0f};
        const int size = std::clamp(thumb_height / 7, 10, 20);
        for (size_t r = 0; r < rows.size(); ++r) {
            const int middle = kGap + int(r) * row_height + thumb_height / 2;
            if (!OIIO::ImageBufAlgo::render_text(buf, 6, middle, rows[r].label, size, font_path,
                                                 white, OIIO::ImageBufAlgo::TextAlignX::Left,
                                                 OIIO::ImageBufAlgo::TextAlignY::Center)) {
                (void)buf.geterror();
                break;
            }
        }
    }
    return sheet;
}

void write_contact_sheet_png(const std::string& path, const std::vector<ContactSheetRow>& rows,
                             int thumb_width, const std::string& font_path) {
    write_image_file(path, make_contact_sheet(rows, thumb_width, font_path), "png", "",
                     "contact sheet PNG");
}

}  // namespace ov9d
