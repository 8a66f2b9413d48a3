// Precision curves as a picture: panels of lines (one per category, the mean in black), drawn
// once as a display list and rendered to SVG (text) or PNG (OpenImageIO's lines and text).
#pragma once

#include <string>
#include <vector>

#include "ov9d/io/preview.h"
#include "ov9d/io/rgb_image.h"

namespace ov9d {

struct CurveSeries {
    std::string label;
    std::vector<double> x, y;  // y in [0, 1]
    bool emphasised = false;   // drawn black and thicker (the mean)
};

struct CurvePanel {
    std::string title;    // "3D IoU"
    std::string x_label;  // "IoU threshold"
    double x_max = 1;     // x runs from 0 to x_max
    std::vector<CurveSeries> series;
};

std::string curves_svg(const std::vector<CurvePanel>& panels);
Rgb8Image curves_png(const std::vector<CurvePanel>& panels,
                     const std::string& font_path = kPreviewFontPath);

}  // namespace ov9d
