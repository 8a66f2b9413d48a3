// preview.png: a frame at a glance. Four panels side by side — RGB, depth, visible masks, NOCS —
// each under a small text label, so a human can check a render without a viewer for 16-bit PNGs.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ov9d/io/bop_images.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"

namespace ov9d {

// fonts-dejavu-core's sans font; OpenImageIO finds no default font on Debian.
constexpr const char* kPreviewFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// The frame's images, all of one size.
struct PreviewInputs {
    const Rgb8Image* rgb = nullptr;                // 3-channel sRGB
    const std::vector<float>* depth_mm = nullptr;  // 0 = no surface
    std::vector<const MaskImage*> masks_visib;     // by gt index
    const NocsMap* nocs = nullptr;
};

// The panels with a label band above them. Depth is normalised over its valid pixels (near is
// bright, invalid black); each object's visible mask gets its own colour. With the font file
// missing (or unreadable), the band stays blank: a preview is never worth failing a render for.
// Throws ov9d::Error (file "") if an input is missing or of another size.
Rgb8Image make_preview(const PreviewInputs& inputs,
                       const std::string& font_path = kPreviewFontPath);

// Equal-sized 3-channel panels side by side under a grey band with one label each (the layout
// of make_preview, for other pictures of a frame). Throws ov9d::Error (file "") when there is
// no panel or they differ in size.
Rgb8Image labelled_panels(const std::vector<Rgb8Image>& panels,
                          const std::vector<std::string>& labels,
                          const std::string& font_path = kPreviewFontPath);

// make_preview written as PNG, atomically.
void write_preview_png(const std::string& path, const PreviewInputs& inputs,
                       const std::string& font_path = kPreviewFontPath);

// The depth colour ramp at t ∈ [0, 1] (clamped): dark indigo through blue, teal and green to
// yellow, luminance rising monotonically so the ordering survives greyscale printing.
Eigen::Vector3f depth_ramp(float t);
// The mask colour of gt index g: hues a golden-ratio turn apart, so neighbours differ strongly.
Eigen::Vector3f object_colour(int g);

}  // namespace ov9d
