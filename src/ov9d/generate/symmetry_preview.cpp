#include "ov9d/generate/symmetry_preview.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "ov9d/core/error.h"
#include "ov9d/generate/studio_lighting.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/render/shape_bvh.h"
#include "ov9d/scene/look_at.h"

namespace ov9d {

namespace {

constexpr const char* kWhat = "symmetry preview";
// render frame's sky and path length, so a preview looks like the frames it stands for.
constexpr int kMaxDepth = 4;
constexpr double kAxisHalfLengthDiameters = 0.6;
constexpr int kDifferenceGain = 4;
constexpr int kGap = 2;
constexpr std::uint8_t kGapGrey = 24;

void validate(const PreviewSettings& s) {
    auto fail = [](const std::string& what) { throw Error(kWhat, what); };
    if (s.size < 8 || s.size > 4096) fail("size must be within [8, 4096] pixels");
    if (s.spp < 1 || s.spp > 65536) fail("spp must be within [1, 65536]");
    if (s.views < 1 || s.views > 64) fail("views must be within [1, 64]");
    if (!(std::abs(s.elevation_deg) <= 90)) fail("elevation must be within [-90, 90] degrees");
    if (!(s.distance_diagonals > 0.5) || !std::isfinite(s.distance_diagonals))
        fail("distance must be a finite number of bbox diagonals above 0.5");
}

Vec3 bbox_centre(const ObjectInfo& info) {
    return info.bbox_min_mm + info.bbox_size_mm / 2;
}

struct RenderedView {
    Rgb8Image image;
    std::vector<std::uint8_t> visible;  // 1 where the object is the surface at the pixel centre
    double coverage = 0;
};

// Every view of the object standing at world_from_model. View k's pixel samples are keyed by k
// alone, so two placements of the object see the same noise.
std::vector<RenderedView> render_views(const EmbreeDevice& device, const ShapeBvh& shape,
                                       const ObjectInfo& info, const std::vector<Camera>& cameras,
                                       const RigidTransform& world_from_model, int spp) {
    const Environment environment(Rgb::Constant(kStudioSkyRadiance));
    std::vector<RenderedView> views;
    for (size_t k = 0; k < cameras.size(); ++k) {
        const Camera& camera = cameras[k];
        FrameSetup setup;
        setup.instances = {{&shape, camera.cam_from_world * world_from_model, false}};
        setup.rect_lights = {
            studio_top_light(bbox_centre(info), info.diagonal_mm(), camera.cam_from_world)};
        setup.environment = &environment;
        setup.background.kind = Background::Kind::Environment;
        RenderSettings settings;
        settings.spp = spp;
        settings.max_depth = kMaxDepth;
        settings.frame_key = k;
        FrameImages images = render_frame(device, setup, camera, settings);
        const double pixels = double(camera.width) * camera.height;
        ObjectImages& object = images.objects.at(0);
        views.push_back({std::move(images.rgb8), std::move(object.mask_visib.pixels),
                         object.gt_info.px_count_visib / pixels});
    }
    return views;
}

// The part of segment [a, b] (camera frame) in front of z = z_min; false if none is.
bool clip_to_front(Vec3* a, Vec3* b, double z_min) {
    if (a->z() < z_min && b->z() < z_min) return false;
    const auto cut = [z_min](const Vec3& from, const Vec3& to) {
        return from + (z_min - from.z()) / (to.z() - from.z()) * (to - from);
    };
    if (a->z() < z_min) *a = cut(*a, *b);
    if (b->z() < z_min) *b = cut(*b, *a);
    return true;
}

// A line `thickness` pixels wide: render_line's one-pixel line, repeated shifted right and down,
// so the pixel under each end point always gets the colour.
void draw_thick_line(OIIO::ImageBuf* buf, const Vec2& a, const Vec2& b, int thickness,
                     const float colour[3]) {
    const int x0 = int(std::floor(a.x())), y0 = int(std::floor(a.y()));
    const int x1 = int(std::floor(b.x())), y1 = int(std::floor(b.y()));
    for (int dy = 0; dy < thickness; ++dy)
        for (int dx = 0; dx < thickness; ++dx)
            OIIO::ImageBufAlgo::render_line(*buf, x0 + dx, y0 + dy, x1 + dx, y1 + dy, {colour, 3});
}

void draw_axis(OIIO::ImageBuf* buf, const Camera& camera, const ObjectInfo& info,
               const PreviewAxis& axis, int k, const std::string& font_path) {
    const Vec3 half = kAxisHalfLengthDiameters * info.diameter_mm * axis.axis.normalized();
    Vec3 minus_cam = camera.cam_from_world * (axis.offset - half);
    Vec3 plus_cam = camera.cam_from_world * (axis.offset + half);
    const Vec3 plus_unclipped = plus_cam;
    // A user's offset may put the axis through the camera; keep what lies well in front of it.
    const double z_min = 0.05 * (camera.cam_from_world * bbox_centre(info)).z();
    if (!clip_to_front(&minus_cam, &plus_cam, z_min)) return;
    const std::array<std::uint8_t, 3> bytes = preview_axis_colour(k);
    const float colour[3] = {bytes[0] / 255.0f, bytes[1] / 255.0f, bytes[2] / 255.0f};
    const Vec2 minus_uv = camera.project(minus_cam), plus_uv = camera.project(plus_cam);
    draw_thick_line(buf, minus_uv, plus_uv, std::max(1, camera.width / 128), colour);

    std::error_code ec;
    if (plus_cam != plus_unclipped || !std::filesystem::is_regular_file(font_path, ec)) return;
    // The label's centre one font size beyond the + end, so it never hides the line's end.
    const int font_size = std::max(10, camera.width / 16);
    const Vec2 along = plus_uv - minus_uv;
    const Vec2 at = along.norm() > 0 ? Vec2(plus_uv + font_size * along.normalized()) : plus_uv;
    if (!OIIO::ImageBufAlgo::render_text(*buf, int(std::lround(at.x())), int(std::lround(at.y())),
                                         std::to_string(k + 1), font_size, font_path, {colour, 3},
                                         OIIO::ImageBufAlgo::TextAlignX::Center,
                                         OIIO::ImageBufAlgo::TextAlignY::Center, 1))
        (void)buf->geterror();  // a font that fails to load only costs the label
}

void check_axes(const std::vector<PreviewAxis>& axes) {
    for (size_t k = 0; k < axes.size(); ++k)
        if (!axes[k].axis.allFinite() || !axes[k].offset.allFinite() || !(axes[k].axis.norm() > 0))
            throw Error(kWhat, "axis " + std::to_string(k + 1) +
                                   " needs a finite, non-zero direction and a finite offset");
}

void check_same_size(const Rgb8Image& a, const Rgb8Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != 3 || b.channels != 3 ||
        a.pixels.size() != b.pixels.size() ||
        a.pixels.size() != size_t(a.width) * size_t(a.height) * 3)
        throw Error("", "image difference: the images are not both 3-channel and of one size");
}

// Σ over channels |a − b| at the pixel whose first channel is pixels[p]: 0…765.
int channel_sum(const Rgb8Image& a, const Rgb8Image& b, size_t p) {
    int s = 0;
    for (int c = 0; c < 3; ++c) s += std::abs(int(a.pixels[p + c]) - int(b.pixels[p + c]));
    return s;
}

// Black → red → yellow → white as t goes 0 → 1: dark means agreement, and the ramp stays
// readable in grey.
void heat(double t, std::uint8_t* rgb) {
    for (int c = 0; c < 3; ++c)
        rgb[c] = std::uint8_t(std::lround(255 * std::clamp(3 * t - c, 0.0, 1.0)));
}

}  // namespace

std::vector<Camera> preview_cameras(const ObjectInfo& info, const PreviewSettings& settings) {
    validate(settings);
    const double diag = info.diagonal_mm();
    if (!(diag > 0) || !std::isfinite(diag))
        throw Error(kWhat, "the model has a zero-size bounding box");
    const Camera ycbv = ycbv_camera();
    const double f = ycbv.fx() / ycbv.width * settings.size;  // render frame's horizontal FOV
    const Vec3 up_world = Vec3::UnitY(), centre = bbox_centre(info);
    std::vector<Camera> cameras;
    for (int k = 0; k < settings.views; ++k) {
        Camera camera;
        camera.width = camera.height = settings.size;
        camera.K << f, 0, settings.size / 2.0, 0, f, settings.size / 2.0, 0, 0, 1;
        const double azimuth = kAzimuthOffsetDeg + 360.0 * k / settings.views;
        const Vec3 eye = centre + settings.distance_diagonals * diag *
                                      direction_from_azimuth_elevation(
                                          azimuth, settings.elevation_deg, up_world);
        camera.cam_from_world = cam_from_world_look_at(eye, centre, up_world);
        cameras.push_back(camera);
    }
    return cameras;
}

std::array<std::uint8_t, 3> preview_axis_colour(int k) {
    static const std::array<std::array<std::uint8_t, 3>, 8> kColours = {{{235, 50, 40},
                                                                         {40, 200, 70},
                                                                         {60, 120, 255},
                                                                         {245, 205, 0},
                                                                         {225, 60, 225},
                                                                         {0, 210, 225},
                                                                         {255, 140, 20},
                                                                         {250, 250, 250}}};
    return kColours[size_t(((k % 8) + 8) % 8)];
}

std::vector<PreviewView> render_object_views(const EmbreeDevice& device, const Model& model,
                                             const std::vector<PreviewAxis>& axes,
                                             const PreviewSettings& settings,
                                             const std::string& font_path) {
    check_axes(axes);
    const std::vector<Camera> cameras = preview_cameras(model.info, settings);
    const ShapeBvh shape(device, model.mesh);
    std::vector<RenderedView> rendered =
        render_views(device, shape, model.info, cameras, RigidTransform::identity(), settings.spp);
    std::vector<PreviewView> views;
    for (size_t v = 0; v < rendered.size(); ++v) {
        PreviewView view{std::move(rendered[v].image), cameras[v], rendered[v].coverage};
        OIIO::ImageSpec spec(view.image.width, view.image.height, 3, OIIO::TypeDesc::UINT8);
        OIIO::ImageBuf buf(spec, view.image.pixels.data());  // draws straight into the image
        for (size_t k = 0; k < axes.size(); ++k)
            draw_axis(&buf, view.camera, model.info, axes[k], int(k), font_path);
        views.push_back(std::move(view));
    }
    return views;
}

SymmetryComparison compare_symmetry(const EmbreeDevice& device, const Model& model,
                                    const RigidTransform& model_from_model,
                                    const PreviewSettings& settings) {
    if (!is_finite(model_from_model) || !is_rotation(model_from_model.R))
        throw Error(kWhat, "the symmetry must be a finite rotation and translation");
    const std::vector<Camera> cameras = preview_cameras(model.info, settings);
    const ShapeBvh shape(device, model.mesh);
    std::vector<RenderedView> original =
        render_views(device, shape, model.info, cameras, RigidTransform::identity(), settings.spp);
    std::vector<RenderedView> rotated =
        render_views(device, shape, model.info, cameras, model_from_model, settings.spp);
    SymmetryComparison out;
    for (size_t v = 0; v < original.size(); ++v) {
        std::vector<std::uint8_t> either = original[v].visible;
        for (size_t p = 0; p < either.size(); ++p) either[p] |= rotated[v].visible[p];
        out.difference.push_back(difference_image(original[v].image, rotated[v].image));
        out.mean_difference.push_back(mean_difference(original[v].image, rotated[v].image, either));
        out.original.push_back(std::move(original[v].image));
        out.rotated.push_back(std::move(rotated[v].image));
    }
    return out;
}

Rgb8Image difference_image(const Rgb8Image& a, const Rgb8Image& b) {
    check_same_size(a, b);
    Rgb8Image out{a.width, a.height, 3, std::vector<std::uint8_t>(a.pixels.size())};
    for (size_t p = 0; p < a.pixels.size(); p += 3)
        heat(std::min(1.0, kDifferenceGain * channel_sum(a, b, p) / 765.0), &out.pixels[p]);
    return out;
}

double mean_difference(const Rgb8Image& a, const Rgb8Image& b,
                       const std::vector<std::uint8_t>& counted) {
    check_same_size(a, b);
    const size_t n = a.pixels.size() / 3;
    if (!counted.empty() && counted.size() != n)
        throw Error("", "mean difference: the pixel selection is not of the images' size");
    std::uint64_t total = 0, pixels = 0;
    for (size_t p = 0; p < n; ++p) {
        if (!counted.empty() && !counted[p]) continue;
        total += std::uint64_t(channel_sum(a, b, 3 * p));
        ++pixels;
    }
    return pixels ? double(total) / (765.0 * double(pixels)) : 0.0;
}

Rgb8Image side_by_side(const std::vector<Rgb8Image>& images) {
    if (images.empty()) throw Error("", "side by side: no image");
    int width = -kGap, height = 0;
    for (const Rgb8Image& image : images) {
        if (image.channels != 3 ||
            image.pixels.size() != size_t(image.width) * size_t(image.height) * 3)
            throw Error("", "side by side: an image is not 3-channel or not of its size");
        width += image.width + kGap;
        height = std::max(height, image.height);
    }
    Rgb8Image out{std::max(width, 0), height, 3, {}};
    out.pixels.assign(size_t(out.width) * size_t(height) * 3, kGapGrey);
    int left = 0;
    for (const Rgb8Image& image : images) {
        for (int y = 0; y < image.height; ++y)
            std::copy_n(&image.pixels[size_t(y) * image.width * 3], size_t(image.width) * 3,
                        &out.pixels[(size_t(y) * out.width + left) * 3]);
        left += image.width + kGap;
    }
    return out;
}

std::string encode_png(const Rgb8Image& image) {
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0 ||
        image.pixels.size() != size_t(image.width) * size_t(image.height) * image.channels)
        throw Error("", "encode PNG: the image's pixels do not match its size");
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
    if (!out || !out->supports("ioproxy"))
        throw Error("", "encode PNG: OpenImageIO has no in-memory PNG writer");
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    const OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    bool ok = out->set_ioproxy(&memory) && out->open("memory.png", spec) &&
              out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data());
    ok = out->close() && ok;
    if (!ok) throw Error("", "encode PNG: " + out->geterror());
    return std::string(bytes.begin(), bytes.end());
}

}  // namespace ov9d
