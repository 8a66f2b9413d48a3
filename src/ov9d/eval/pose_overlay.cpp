#include "ov9d/eval/pose_overlay.h"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "ov9d/core/camera.h"
#include "ov9d/core/error.h"
#include "ov9d/eval/box_iou.h"

namespace ov9d {
namespace {

void line(OIIO::ImageBuf& buf, const Mat3& K, const Vec3& a, const Vec3& b,
          const float (&color)[3]) {
    constexpr double kNear = 1.0;  // mm: an end behind (or at) the camera cannot be projected
    if (a.z() < kNear || b.z() < kNear) return;
    const Vec3 pa = K * a, pb = K * b;
    const double xa = pa.x() / pa.z(), ya = pa.y() / pa.z(), xb = pb.x() / pb.z(),
                 yb = pb.y() / pb.z();
    // Continuous coordinates to pixel indices: the pixel containing the point.
    const double len = std::hypot(xb - xa, yb - ya);
    if (!(len < 1e5)) return;  // absurd projections (a point grazing the image plane)
    const double nx = len > 0 ? -(yb - ya) / len : 0, ny = len > 0 ? (xb - xa) / len : 0;
    for (double o : {-0.5, 0.5})
        OIIO::ImageBufAlgo::render_line(buf, int(std::floor(xa + o * nx)),
                                        int(std::floor(ya + o * ny)), int(std::floor(xb + o * nx)),
                                        int(std::floor(yb + o * ny)), color, true);
}

}  // namespace

void draw_boxes(Rgb8Image* image, const Mat3& K, const std::vector<OverlayBox>& boxes) {
    OIIO::ImageSpec spec(image->width, image->height, 3, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf buf(spec, image->pixels.data());
    static const float axis_colors[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const OverlayBox& b : boxes) {
        const std::array<Vec3, 8> c = box_corners(b.box);
        // Corner i has bit k set where coordinate k is +size/2: edges join corners one bit apart.
        for (int i = 0; i < 8; ++i)
            for (int k = 0; k < 3; ++k)
                if (!(i & (1 << k))) line(buf, K, c[i], c[i | (1 << k)], b.color);
        for (int k = 0; k < 3; ++k)
            line(buf, K, b.box.t, b.box.t + b.box.R.col(k) * (0.5 * b.box.size[k]), axis_colors[k]);
    }
}

Rgb8Image nocs_to_rgb8(const NocsImage& nocs) {
    Rgb8Image out;
    out.width = nocs.width;
    out.height = nocs.height;
    out.channels = 3;
    out.pixels.resize(std::size_t(nocs.width) * nocs.height * 3);
    for (std::size_t i = 0; i < out.pixels.size(); ++i) {
        const float v = nocs.pixels[i];
        out.pixels[i] =
            std::isfinite(v) ? std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)) : 0;
    }
    return out;
}

void add_pose_nocs(const DepthImage& depth, double depth_scale, const Mat3& K,
                   const MaskImage& mask, const Pose9D& pose, NocsImage* out) {
    if (mask.width != depth.width || mask.height != depth.height || out->width != depth.width ||
        out->height != depth.height || out->channels != 3)
        throw Error("", "the mask, the depth image and the NOCS picture differ in size");
    const double diag = pose.size.norm();
    if (!(diag > 0)) return;
    const Mat3 Rt = pose.R.transpose();
    for (int v = 0; v < depth.height; ++v)
        for (int u = 0; u < depth.width; ++u) {
            if (!mask.at(u, v) || depth.at(u, v) == 0) continue;
            const Vec3 p_cam = back_project_pixel_centre(K, u, v, depth.at(u, v) * depth_scale);
            const Vec3 n = (Rt * (p_cam - pose.t)) / diag + Vec3::Constant(0.5);
            for (int c = 0; c < 3; ++c)
                out->at(u, v, c) = float(std::clamp(n[c], 1e-6, 1.0));  // never "none"
        }
}

}  // namespace ov9d
