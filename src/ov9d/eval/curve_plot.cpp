#include "ov9d/eval/curve_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace ov9d {
namespace {

struct Color {
    float r, g, b;
};
struct Segment {
    double x0, y0, x1, y1;
    Color color;
    int width;
};
struct Label {
    double x, y;
    std::string text;
    int size;
    Color color;
    int align;  // −1 left, 0 centre, 1 right
};
struct DisplayList {
    int width = 0, height = 0;
    std::vector<Segment> segments;
    std::vector<Label> labels;
};

// Tableau's ten colours: distinct for up to ten categories, then they repeat.
constexpr std::array<Color, 10> kPalette = {{{0.12f, 0.47f, 0.71f},
                                             {1.00f, 0.50f, 0.05f},
                                             {0.17f, 0.63f, 0.17f},
                                             {0.84f, 0.15f, 0.16f},
                                             {0.58f, 0.40f, 0.74f},
                                             {0.55f, 0.34f, 0.29f},
                                             {0.89f, 0.47f, 0.76f},
                                             {0.50f, 0.50f, 0.50f},
                                             {0.74f, 0.74f, 0.13f},
                                             {0.09f, 0.75f, 0.81f}}};
constexpr Color kBlack{0, 0, 0}, kGrey{0.85f, 0.85f, 0.85f};

constexpr int kPanelW = 360, kPanelH = 300, kMarginL = 50, kMarginR = 16, kMarginT = 30,
              kMarginB = 44, kLegendW = 150;

DisplayList layout(const std::vector<CurvePanel>& panels) {
    DisplayList d;
    d.width = int(panels.size()) * kPanelW + kLegendW;
    d.height = kPanelH;
    for (std::size_t p = 0; p < panels.size(); ++p) {
        const CurvePanel& panel = panels[p];
        const double left = double(p) * kPanelW + kMarginL,
                     right = double(p + 1) * kPanelW - kMarginR;
        const double top = kMarginT, bottom = kPanelH - kMarginB;
        auto px = [&](double x) {
            return left + (right - left) * std::clamp(x / panel.x_max, 0.0, 1.0);
        };
        auto py = [&](double y) { return bottom - (bottom - top) * std::clamp(y, 0.0, 1.0); };
        for (int k = 0; k <= 4; ++k) {  // grid and ticks at fifths
            const double fx = panel.x_max * k / 4, fy = k / 4.0;
            d.segments.push_back({px(fx), top, px(fx), bottom, kGrey, 1});
            d.segments.push_back({left, py(fy), right, py(fy), kGrey, 1});
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", fx);
            d.labels.push_back({px(fx), bottom + 14, buf, 11, kBlack, 0});
            std::snprintf(buf, sizeof buf, "%g", fy);
            d.labels.push_back({left - 6, py(fy), buf, 11, kBlack, 1});
        }
        d.segments.push_back({left, bottom, right, bottom, kBlack, 1});
        d.segments.push_back({left, top, left, bottom, kBlack, 1});
        d.labels.push_back({(left + right) / 2, 16, panel.title, 13, kBlack, 0});
        d.labels.push_back({(left + right) / 2, bottom + 32, panel.x_label, 11, kBlack, 0});
        for (std::size_t s = 0; s < panel.series.size(); ++s) {
            const CurveSeries& c = panel.series[s];
            const Color color = c.emphasised ? kBlack : kPalette[s % kPalette.size()];
            for (std::size_t i = 1; i < c.x.size() && i < c.y.size(); ++i)
                d.segments.push_back({px(c.x[i - 1]), py(c.y[i - 1]), px(c.x[i]), py(c.y[i]), color,
                                      c.emphasised ? 3 : 2});
        }
    }
    if (!panels.empty()) {  // the legend, from the first panel's series
        const double x = double(panels.size()) * kPanelW + 8;
        for (std::size_t s = 0; s < panels[0].series.size(); ++s) {
            const CurveSeries& c = panels[0].series[s];
            const Color color = c.emphasised ? kBlack : kPalette[s % kPalette.size()];
            const double y = kMarginT + 16.0 * double(s);
            d.segments.push_back({x, y, x + 18, y, color, c.emphasised ? 3 : 2});
            d.labels.push_back({x + 24, y, c.label, 11, kBlack, -1});
        }
    }
    return d;
}

std::string svg_color(const Color& c) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(c.r * 255 + 0.5f), int(c.g * 255 + 0.5f),
                  int(c.b * 255 + 0.5f));
    return buf;
}

std::string xml_escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        if (ch == '&')
            out += "&amp;";
        else if (ch == '<')
            out += "&lt;";
        else if (ch == '>')
            out += "&gt;";
        else if (ch == '"')
            out += "&quot;";
        else
            out += ch;
    }
    return out;
}

}  // namespace

std::string curves_svg(const std::vector<CurvePanel>& panels) {
    const DisplayList d = layout(panels);
    std::ostringstream out;
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << d.width << "\" height=\""
        << d.height << "\" viewBox=\"0 0 " << d.width << ' ' << d.height
        << "\" font-family=\"DejaVu Sans, sans-serif\">\n<rect width=\"100%\" height=\"100%\" "
           "fill=\"white\"/>\n";
    char buf[256];
    for (const Segment& s : d.segments) {
        std::snprintf(buf, sizeof buf,
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                      "stroke-width=\"%d\" stroke-linecap=\"round\"/>\n",
                      s.x0, s.y0, s.x1, s.y1, svg_color(s.color).c_str(), s.width);
        out << buf;
    }
    for (const Label& l : d.labels) {
        const char* anchor = l.align < 0 ? "start" : l.align > 0 ? "end" : "middle";
        std::snprintf(buf, sizeof buf,
                      "<text x=\"%.1f\" y=\"%.1f\" font-size=\"%d\" text-anchor=\"%s\" "
                      "dominant-baseline=\"middle\" fill=\"%s\">",
                      l.x, l.y, l.size, anchor, svg_color(l.color).c_str());
        out << buf << xml_escape(l.text) << "</text>\n";
    }
    out << "</svg>\n";
    return out.str();
}

Rgb8Image curves_png(const std::vector<CurvePanel>& panels, const std::string& font_path) {
    const DisplayList d = layout(panels);
    Rgb8Image image;
    image.width = d.width;
    image.height = d.height;
    image.channels = 3;
    image.pixels.assign(std::size_t(d.width) * d.height * 3, 255);
    OIIO::ImageSpec spec(d.width, d.height, 3, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf buf(spec, image.pixels.data());
    for (const Segment& s : d.segments) {
        const float color[3] = {s.color.r, s.color.g, s.color.b};
        // A wide line as parallel 1-pixel lines, offset across its direction.
        const double len = std::hypot(s.x1 - s.x0, s.y1 - s.y0);
        const double nx = len > 0 ? -(s.y1 - s.y0) / len : 0,
                     ny = len > 0 ? (s.x1 - s.x0) / len : 0;
        for (int w = 0; w < s.width; ++w) {
            const double o = w - (s.width - 1) / 2.0;
            OIIO::ImageBufAlgo::render_line(
                buf, int(std::lround(s.x0 + o * nx)), int(std::lround(s.y0 + o * ny)),
                int(std::lround(s.x1 + o * nx)), int(std::lround(s.y1 + o * ny)), color, true);
        }
    }
    std::error_code ec;
    if (!font_path.empty() && std::filesystem::is_regular_file(font_path, ec)) {
        for (const Label& l : d.labels) {
            const float color[3] = {l.color.r, l.color.g, l.color.b};
            const auto ax = l.align < 0   ? OIIO::ImageBufAlgo::TextAlignX::Left
                            : l.align > 0 ? OIIO::ImageBufAlgo::TextAlignX::Right
                                          : OIIO::ImageBufAlgo::TextAlignX::Center;
            if (!OIIO::ImageBufAlgo::render_text(buf, int(l.x), int(l.y), l.text, l.size, font_path,
                                                 color, ax,
                                                 OIIO::ImageBufAlgo::TextAlignY::Center)) {
                (void)buf.geterror();
                break;
            }
        }
    }
    return image;
}

}  // namespace ov9d
