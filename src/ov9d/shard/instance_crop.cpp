// The instance crop's geometry: which instances, which window, which intrinsics.
#include "ov9d/shard/instance_crop.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ov9d/core/error.h"

namespace ov9d {

namespace {

std::string number_text(double value) {
    std::ostringstream out;
    out << value;  // 6 significant digits: "0.2", "0.15", not "0.200000"
    return out.str();
}

bool positive_finite(double value) {
    return std::isfinite(value) && value > 0;
}

}  // namespace

void check_instance_crop_settings(const InstanceCropSettings& settings) {
    if (settings.out_size <= 0)
        throw Error(
            "", "instance crop size must be positive, got " + std::to_string(settings.out_size));
    if (!positive_finite(settings.side_scale))
        throw Error("", "instance crop side scale must be positive, got " +
                            number_text(settings.side_scale));
    if (!positive_finite(settings.max_side))
        throw Error("", "instance crop maximum side must be positive, got " +
                            number_text(settings.max_side));
    if (settings.min_box_px < 0)
        throw Error("", "instance crop minimum box must not be negative, got " +
                            std::to_string(settings.min_box_px));
}

CropBox instance_crop_box(const std::array<int, 4>& bbox_visib,
                          const InstanceCropSettings& settings) {
    const int w = bbox_visib[2], h = bbox_visib[3];
    if (w < 0 || h < 0 || std::max(w, h) == 0)
        throw Error("", "no crop box for bbox_visib [" + std::to_string(bbox_visib[0]) + ", " +
                            std::to_string(bbox_visib[1]) + ", " + std::to_string(w) + ", " +
                            std::to_string(h) + "]: the instance is not visible");
    const double centre_x = bbox_visib[0] + (w + 1) / 2.0;
    const double centre_y = bbox_visib[1] + (h + 1) / 2.0;
    const double side = std::min(settings.side_scale * std::max(w, h), settings.max_side);
    return {centre_x - side / 2, centre_y - side / 2, side};
}

std::string instance_crop_skip_reason(const SceneGtInfo& info,
                                      const InstanceCropSettings& settings) {
    const int w = info.bbox_visib[2], h = info.bbox_visib[3];
    if (w < 0 || h < 0) return "not visible";
    // Written so that a NaN visib_fract is skipped too.
    if (!(info.visib_fract > settings.min_visib_fract))
        return "visib_fract " + number_text(info.visib_fract) +
               " <= " + number_text(settings.min_visib_fract);
    const int longer = std::max(w, h);
    // A 0-px box has no crop at all, whatever the minimum.
    if (longer < settings.min_box_px || longer == 0)
        return "box " + std::to_string(longer) + " px < " +
               std::to_string(std::max(settings.min_box_px, 1)) + " px";
    return "";
}

Mat3 cropped_intrinsics(const Mat3& K, const CropBox& box, int out_size) {
    if (out_size <= 0 || !positive_finite(box.side))
        throw Error("", "a crop needs a positive size and side, got " + std::to_string(out_size) +
                            " and " + number_text(box.side));
    const double k = out_size / box.side;
    // u' = (u − x0)·k applied after K; the skew, if any, scales with fx.
    Mat3 crop_from_source;
    crop_from_source << k, 0, -k * box.x0, 0, k, -k * box.y0, 0, 0, 1;
    return crop_from_source * K;
}

}  // namespace ov9d
