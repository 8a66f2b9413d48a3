#include "ov9d/check/instance_checks.h"

#include <cmath>

#include "ov9d/check/pixel_set.h"
#include "ov9d/io/bop_json.h"

namespace ov9d::check_detail {

namespace {

std::string pixels(int n) {
    return std::to_string(n) + (n == 1 ? " pixel" : " pixels");
}

bool contains(const std::array<int, 4>& outer, const std::array<int, 4>& inner) {
    return outer[0] <= inner[0] && outer[1] <= inner[1] &&
           outer[0] + outer[2] >= inner[0] + inner[2] && outer[1] + outer[3] >= inner[1] + inner[3];
}

bool is_box(const std::array<int, 4>& b) {
    return b[2] >= 0 && b[3] >= 0;
}

}  // namespace

void check_masks(const InstanceImages& im, bool allow_depth_holes, int im_id, int gt_index,
                 FindingList* findings) {
    if (!im.mask_visib) return;
    const MaskImage& visib = *im.mask_visib;
    if (im.mask) {
        const MaskImage& mask = *im.mask;
        const PixelSet outside = pixel_set(visib.width, visib.height, [&](int x, int y) {
            return visib.at(x, y) && !mask.at(x, y);
        });
        if (outside.count)
            findings->error(
                "mask_visib_in_mask", im.mask_visib_path, im_id, gt_index,
                pixels(outside.count) + " set outside the mask (first at " + outside.first() + ")");
    }
    if (im.depth) {
        const DepthImage& depth = *im.depth;
        const PixelSet holes = pixel_set(visib.width, visib.height, [&](int x, int y) {
            return visib.at(x, y) && depth.at(x, y) == 0;
        });
        if (holes.count)
            findings->add(allow_depth_holes ? Severity::Warning : Severity::Error, "depth",
                          im.depth_path, im_id, gt_index,
                          "no depth (0) at " + pixels(holes.count) + " of mask_visib (first at " +
                              holes.first() + ")");
    }
}

void check_gt_info(const SceneGtInfo& info, const std::string& info_path, const InstanceImages& im,
                   int im_id, int gt_index, FindingList* findings) {
    auto error = [&](const char* check, const std::string& what) {
        findings->error(check, info_path, im_id, gt_index, what);
    };
    PixelSet visib, mask;
    if (im.mask_visib) {
        const MaskImage& m = *im.mask_visib;
        visib = pixel_set(m.width, m.height, [&](int x, int y) { return m.at(x, y) != 0; });
        if (info.px_count_visib != visib.count)
            error("px_count_visib", "px_count_visib is " + std::to_string(info.px_count_visib) +
                                        ", mask_visib has " + pixels(visib.count));
        if (info.bbox_visib != visib.box())
            error("bbox_visib", "bbox_visib is " + box_string(info.bbox_visib) +
                                    ", mask_visib's box is " + box_string(visib.box()));
    }
    if (im.mask) {
        const MaskImage& m = *im.mask;
        mask = pixel_set(m.width, m.height, [&](int x, int y) { return m.at(x, y) != 0; });
        if (im.depth) {
            // bop_toolkit: pixels of the (in-image) silhouette with a depth measurement.
            const DepthImage& d = *im.depth;
            const int valid = pixel_set(m.width, m.height, [&](int x, int y) {
                                  return m.at(x, y) && d.at(x, y);
                              }).count;
            if (info.px_count_valid != valid)
                error("px_count_valid", "px_count_valid is " + std::to_string(info.px_count_valid) +
                                            ", the mask has " + pixels(valid) + " with depth > 0");
        }
        // px_count_all counts past the image border too, so the in-image mask is a lower bound.
        if (info.px_count_all < mask.count)
            error("px_count_all", "px_count_all is " + std::to_string(info.px_count_all) +
                                      ", less than the mask's " + pixels(mask.count));
    }
    if (info.px_count_all < info.px_count_visib)
        error("px_count_all", "px_count_all is " + std::to_string(info.px_count_all) +
                                  ", less than px_count_visib " +
                                  std::to_string(info.px_count_visib));

    const double want_fract =
        info.px_count_all > 0 ? double(info.px_count_visib) / info.px_count_all : 0.0;
    if (!(std::abs(info.visib_fract - want_fract) <= 1e-6 * want_fract + 1e-9))
        error("visib_fract", "visib_fract is " + python_float_repr(info.visib_fract) +
                                 ", px_count_visib / px_count_all is " +
                                 python_float_repr(want_fract));

    // bbox_obj may reach past the border; it must hold what the image shows of the object.
    if (info.px_count_visib > 0) {
        std::array<int, 4> shown = {-1, -1, -1, -1};
        const char* shown_name = "";
        if (mask.count) {
            shown = mask.box(), shown_name = "the mask's box";
        } else if (visib.count) {
            shown = visib.box(), shown_name = "mask_visib's box";
        } else if (is_box(info.bbox_visib)) {
            shown = info.bbox_visib, shown_name = "bbox_visib";
        }
        if (!is_box(info.bbox_obj))
            error("bbox_obj", "bbox_obj is " + box_string(info.bbox_obj) +
                                  " although px_count_visib is " +
                                  std::to_string(info.px_count_visib));
        else if (is_box(shown) && !contains(info.bbox_obj, shown))
            error("bbox_obj", "bbox_obj " + box_string(info.bbox_obj) + " does not contain " +
                                  shown_name + " " + box_string(shown));
    }
}

bool check_pose(const SceneGtInstance& gt, const std::string& gt_path, int im_id, int gt_index,
                FindingList* findings) {
    const RigidTransform& T = gt.cam_from_model;
    if (!is_finite(T)) {
        findings->error("pose", gt_path, im_id, gt_index, "cam_R_m2c or cam_t_m2c is not finite");
        return false;
    }
    // The reader's tolerance: BOP prints rotations with 6–8 digits.
    if (!is_rotation(T.R, 1e-3)) {
        findings->error("pose", gt_path, im_id, gt_index, "cam_R_m2c is not a rotation matrix");
        return false;
    }
    if (!(T.t.z() > 0)) {
        findings->error(
            "pose", gt_path, im_id, gt_index,
            "the object is behind the camera: cam_t_m2c z = " + python_float_repr(T.t.z()) + " mm");
        return false;
    }
    return true;
}

}  // namespace ov9d::check_detail
