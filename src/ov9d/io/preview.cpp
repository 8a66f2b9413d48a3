#include "ov9d/io/preview.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "ov9d/core/error.h"
#include "ov9d/io/image_file.h"

namespace ov9d {

namespace {

constexpr int kPanels = 4;
constexpr std::uint8_t kBandGrey = 40;

std::uint8_t to_byte(float v) {
    return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

void check_inputs(const PreviewInputs& in) {
    if (!in.rgb || !in.depth_mm || !in.nocs) throw Error("", "preview: an input image is missing");
    const int W = in.rgb->width, H = in.rgb->height;
    const size_t n = size_t(std::max(W, 0)) * size_t(std::max(H, 0));
    bool ok = W > 0 && H > 0 && in.rgb->channels == 3 && in.rgb->pixels.size() == 3 * n &&
              in.depth_mm->size() == n && in.nocs->width == W && in.nocs->height == H &&
              in.nocs->nocs.size() == n && in.nocs->visible.size() == n;
    for (const MaskImage* m : in.masks_visib)
        ok = ok && m && m->width == W && m->height == H && m->pixels.size() == n;
    if (!ok) throw Error("", "preview: the images are not all of one size");
}

// Label text size and band height grow with the image, within readable bounds.
int font_size_for(int height) {
    return std::clamp(height / 20, 10, 32);
}

void draw_labels(Rgb8Image* out, int panel_width, int band_height,
                 const std::vector<std::string>& labels, const std::string& font_path) {
    std::error_code ec;
    if (font_path.empty() || !std::filesystem::is_regular_file(font_path, ec)) return;
    OIIO::ImageSpec spec(out->width, out->height, 3, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf buf(spec, out->pixels.data());  // draws straight into out's pixels
    const float white[3] = {1.0f, 1.0f, 1.0f};
    const int size = font_size_for(out->height - band_height);
    for (int k = 0; k < int(labels.size()); ++k) {
        const int x = k * panel_width + size / 2;
        // A font that fails to load only costs the labels; clear the error so it does not
        // surface in an unrelated OIIO message later.
        if (!OIIO::ImageBufAlgo::render_text(buf, x, band_height / 2, labels[k], size, font_path,
                                             white, OIIO::ImageBufAlgo::TextAlignX::Left,
                                             OIIO::ImageBufAlgo::TextAlignY::Center)) {
            (void)buf.geterror();
            return;
        }
    }
}

std::string depth_label(float lo, float hi) {
    if (!(hi >= lo)) return "depth (none)";
    char text[96];
    std::snprintf(text, sizeof text, "depth %.0f-%.0f mm", lo, hi);
    return text;
}

}  // namespace

Eigen::Vector3f depth_ramp(float t) {
    // Five anchors of our own choosing, linearly interpolated; luminance 0.05 … 0.88.
    static const std::array<Eigen::Vector3f, 5> kAnchors = {
        Eigen::Vector3f(0.05f, 0.03f, 0.25f), Eigen::Vector3f(0.20f, 0.25f, 0.60f),
        Eigen::Vector3f(0.10f, 0.55f, 0.55f), Eigen::Vector3f(0.45f, 0.78f, 0.30f),
        Eigen::Vector3f(0.98f, 0.92f, 0.20f)};
    if (!(t > 0)) return kAnchors.front();  // also NaN
    if (t >= 1) return kAnchors.back();
    const float x = t * float(kAnchors.size() - 1);
    const int i = std::min(int(x), int(kAnchors.size()) - 2);
    const float f = x - float(i);
    return (1 - f) * kAnchors[i] + f * kAnchors[i + 1];
}

Eigen::Vector3f object_colour(int g) {
    // HSV with full value and high saturation; the hue steps by the golden ratio's fraction.
    const double hue = std::fmod(0.13 + 0.6180339887498949 * g, 1.0) * 6.0;
    const int sector = int(hue);
    const float f = float(hue - sector), s = 0.75f;
    const float p = 1 - s, q = 1 - s * f, r = 1 - s * (1 - f);
    switch (sector % 6) {
        case 0:
            return {1, r, p};
        case 1:
            return {q, 1, p};
        case 2:
            return {p, 1, r};
        case 3:
            return {p, q, 1};
        case 4:
            return {r, p, 1};
        default:
            return {1, p, q};
    }
}

Rgb8Image labelled_panels(const std::vector<Rgb8Image>& panels,
                          const std::vector<std::string>& labels, const std::string& font_path) {
    if (panels.empty()) throw Error("", "labelled panels: no panel");
    const int W = panels[0].width, H = panels[0].height;
    for (const Rgb8Image& p : panels)
        if (p.width != W || p.height != H || p.channels != 3)
            throw Error("", "labelled panels: the panels are not all of one size");
    const int band = font_size_for(H) * 3 / 2 + 4;
    Rgb8Image out;
    out.width = int(panels.size()) * W;
    out.height = band + H;
    out.channels = 3;
    out.pixels.assign(size_t(out.width) * out.height * 3, 0);
    std::fill(out.pixels.begin(), out.pixels.begin() + size_t(out.width) * band * 3, kBandGrey);
    for (size_t k = 0; k < panels.size(); ++k)
        for (int y = 0; y < H; ++y)
            std::copy_n(&panels[k].pixels[size_t(y) * W * 3], size_t(W) * 3,
                        &out.pixels[(size_t(band + y) * out.width + k * W) * 3]);
    draw_labels(&out, W, band, labels, font_path);
    return out;
}

Rgb8Image make_preview(const PreviewInputs& in, const std::string& font_path) {
    check_inputs(in);
    const int W = in.rgb->width, H = in.rgb->height;
    std::vector<Rgb8Image> panels(
        kPanels, Rgb8Image{W, H, 3, std::vector<std::uint8_t>(size_t(W) * H * 3, 0)});
    auto put = [&](int panel, int x, int y, const Eigen::Vector3f& c) {
        std::uint8_t* px = &panels[panel].pixels[(size_t(y) * W + x) * 3];
        for (int k = 0; k < 3; ++k) px[k] = to_byte(c[k]);
    };
    panels[0] = *in.rgb;

    // Depth range over valid pixels only: the background's 0 would flatten the object.
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (float d : *in.depth_mm)
        if (d > 0 && std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
    const float span = hi > lo ? hi - lo : 1.0f;

    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t p = size_t(y) * W + x;
            const float d = (*in.depth_mm)[p];
            if (d > 0 && std::isfinite(d)) put(1, x, y, depth_ramp(1 - (d - lo) / span));

            for (size_t g = 0; g < in.masks_visib.size(); ++g)
                if (in.masks_visib[g]->pixels[p]) put(2, x, y, object_colour(int(g)));

            if (in.nocs->visible[p]) put(3, x, y, in.nocs->nocs[p]);
        }

    const std::vector<std::string> labels = {
        "rgb", depth_label(lo, hi),
        "mask_visib (" + std::to_string(in.masks_visib.size()) +
            (in.masks_visib.size() == 1 ? " object)" : " objects)"),
        "nocs"};
    return labelled_panels(panels, labels, font_path);
}

void write_preview_png(const std::string& path, const PreviewInputs& inputs,
                       const std::string& font_path) {
    write_image_file(path, make_preview(inputs, font_path), "png", "", "preview PNG");
}

}  // namespace ov9d
