// Pictures for judging a proposed symmetry of an object (the annotation UI): the object from a
// few fixed views with its proposed axes drawn over it, and the object moved by a candidate
// symmetry T in the same views beside their difference from the originals, black where they
// agree. A symmetry leaves the pictures unchanged: the pixel samples depend only on the view, not
// on the geometry, so the rendering noise cancels and what remains is the object's asymmetry.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ov9d/core/camera.h"
#include "ov9d/core/transform.h"
#include "ov9d/io/preview.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/mesh/model.h"
#include "ov9d/render/embree_device.h"

namespace ov9d {

// The views: view k looks at the bbox centre from azimuth kAzimuthOffsetDeg + 360°·k / views
// about the model's +y (OmniObject3D's up; azimuth 0 is +x) at `elevation_deg`, from
// `distance_diagonals` × the bbox diagonal, image up towards +y. Square images with YCB-V's
// horizontal field of view (render frame's), lit as render frame lights: a grey sky of radiance
// 0.3 and a square light of side = diagonal, 3 diagonals above the centre (+y), facing down.
struct PreviewSettings {
    int size = 256;  // pixels, width = height
    int spp = 16;
    int views = 4;
    double elevation_deg = 30;
    double distance_diagonals = 2.5;  // > 0.5: the camera stays outside the bounding sphere
};

// 20° keeps the default four views (and 3, 5, 6, 8 or 12) off the model's x and z axes, so
// none looks straight at a face of the box.
constexpr double kAzimuthOffsetDeg = 20.0;

// A line through `offset` along `axis` (model frame; offset in mm, axis any non-zero length).
struct PreviewAxis {
    Vec3 axis = Vec3::UnitZ();
    Vec3 offset = Vec3::Zero();
};

struct PreviewView {
    Rgb8Image image;      // size × size, sRGB
    Camera camera;        // cam_from_world maps model-frame points (the object stands at identity)
    double coverage = 0;  // fraction of the pixel centres where the object is the visible surface
};

struct SymmetryComparison {
    std::vector<Rgb8Image> original;    // the object at identity, no axes
    std::vector<Rgb8Image> rotated;     // the object at world_from_model = T
    std::vector<Rgb8Image> difference;  // heat map of |original − rotated|, black = equal
    // Per view: mean_difference over the pixels where the object is visible in either picture,
    // so the background's agreement does not dilute it and small objects score like big ones.
    std::vector<double> mean_difference;
};

// The cameras of the views, in order (world = model frame). Throws ov9d::Error (file "symmetry
// preview") on settings out of range or a model with a zero-size bounding box.
std::vector<Camera> preview_cameras(const ObjectInfo& info, const PreviewSettings& settings);

// The colour of axis k (0-based, drawn with label k + 1): eight saturated colours, then again.
std::array<std::uint8_t, 3> preview_axis_colour(int k);

// The object as it is in each view, with each axis drawn over it: a line from offset − h·â to
// offset + h·â, h = 0.6 × diameter, in preview_axis_colour(k), max(1, size / 128) pixels wide
// (the pixel under each projected end always takes the colour), and its label k + 1 centred one
// font size (max(10, size / 16) px) beyond the + end; no labels when the font is missing. Parts of
// an axis behind the camera are cut off. Deterministic: the same bytes for any thread count.
// Throws ov9d::Error on bad settings or a zero (or non-finite) axis.
std::vector<PreviewView> render_object_views(const EmbreeDevice& device, const Model& model,
                                             const std::vector<PreviewAxis>& axes,
                                             const PreviewSettings& settings,
                                             const std::string& font_path = kPreviewFontPath);

// The object at identity and at world_from_model = model_from_model (mm) in the same views, with
// the same pixel samples, and their differences. Throws ov9d::Error on bad settings or a
// transform that is not a finite rotation and translation.
SymmetryComparison compare_symmetry(const EmbreeDevice& device, const Model& model,
                                    const RigidTransform& model_from_model,
                                    const PreviewSettings& settings);

// Per pixel s = Σ over channels |a − b| (0…765), shown as min(1, 4·s / 765) on a ramp black →
// red → yellow → white. Throws ov9d::Error (file "") when the images are not 3-channel and of one
// size.
Rgb8Image difference_image(const Rgb8Image& a, const Rgb8Image& b);

// The mean of s / 765 (in [0, 1]) over the pixels where `counted` is non-zero, or over all pixels
// when it is empty; 0 when none is counted. Throws ov9d::Error (file "") on sizes that differ.
double mean_difference(const Rgb8Image& a, const Rgb8Image& b,
                       const std::vector<std::uint8_t>& counted = {});

// The images in one row, top-aligned, 2 pixels of dark grey between them and below the shorter
// ones. Throws ov9d::Error (file "") on no image or one that is not 3-channel.
Rgb8Image side_by_side(const std::vector<Rgb8Image>& images);

// The image as PNG file bytes, encoded in memory. Throws ov9d::Error (file "") on an image whose
// pixel count does not match its size.
std::string encode_png(const Rgb8Image& image);

}  // namespace ov9d
