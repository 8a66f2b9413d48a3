#include "ov9d/estimate/observation.h"

#include <cmath>
#include <string>

#include "ov9d/core/camera.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

std::string size_text(int w, int h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

}  // namespace

InstanceObservation observe_instance(const DepthImage& depth, double depth_scale, const Mat3& K,
                                     const MaskImage& mask_visib, const NocsImage* nocs) {
    if (mask_visib.width != depth.width || mask_visib.height != depth.height)
        throw Error("", "mask_visib is " + size_text(mask_visib.width, mask_visib.height) +
                            ", the depth image " + size_text(depth.width, depth.height));
    if (nocs && (nocs->width != depth.width || nocs->height != depth.height || nocs->channels != 3))
        throw Error("", "the NOCS map is " + size_text(nocs->width, nocs->height) + " with " +
                            std::to_string(nocs->channels) + " channels, the depth image " +
                            size_text(depth.width, depth.height) + " (3 channels needed)");
    InstanceObservation obs;
    for (int v = 0; v < depth.height; ++v) {
        for (int u = 0; u < depth.width; ++u) {
            if (!mask_visib.at(u, v)) continue;
            ++obs.mask_pixels;
            const std::uint16_t d = depth.at(u, v);
            if (d == 0) continue;
            ++obs.depth_pixels;
            Vec3 n = Vec3::Zero();
            if (nocs) {
                const float x = nocs->at(u, v, 0), y = nocs->at(u, v, 1), z = nocs->at(u, v, 2);
                if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
                    ++obs.nonfinite_nocs;
                    continue;
                }
                if (x == 0 && y == 0 && z == 0) {
                    ++obs.missing_nocs;
                    continue;
                }
                n = Vec3(x, y, z);
            }
            const double z_mm = d * depth_scale;
            obs.points_cam_mm.push_back(back_project_pixel_centre(K, u, v, z_mm));
            if (nocs) obs.nocs01.push_back(n);
        }
    }
    return obs;
}

}  // namespace ov9d
