// contact_sheet.png: many views at a glance — one row per object, its first views as
// thumbnails, the object's name at the row's start.
#pragma once

#include <string>
#include <vector>

#include "ov9d/io/preview.h"
#include "ov9d/io/rgb_image.h"

namespace ov9d {

struct ContactSheetRow {
    std::string label;                  // e.g. "bottle_001"
    std::vector<Rgb8Image> thumbnails;  // any sizes; scaled to the sheet's thumbnail width
};

// Box-filtered downscale to `width` (height keeps the aspect ratio); an image no wider is copied.
Rgb8Image downscale_rgb(const Rgb8Image& image, int width);

// Rows top to bottom, thumbnails `thumb_width` wide with a 2-pixel gap, a label column on the
// left. Throws ov9d::Error (file "") when there is nothing to show.
Rgb8Image make_contact_sheet(const std::vector<ContactSheetRow>& rows, int thumb_width = 128,
                             const std::string& font_path = kPreviewFontPath);
void write_contact_sheet_png(const std::string& path, const std::vector<ContactSheetRow>& rows,
                             int thumb_width = 128,
                             const std::string& font_path = kPreviewFontPath);

}  // namespace ov9d
