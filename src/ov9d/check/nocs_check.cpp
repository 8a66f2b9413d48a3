#include "ov9d/check/nocs_check.h"

#include <algorithm>
#include <cmath>

namespace ov9d {

Vec3 nocs_of_model_point(const Vec3& p_model, const ObjectInfo& model) {
    const Vec3 centre = model.bbox_min_mm + 0.5 * model.bbox_size_mm;
    return (p_model - centre) / model.diagonal_mm() + Vec3::Constant(0.5);
}

double nocs_tolerance(const Vec3& p_cam, double depth_scale, const ObjectInfo& model) {
    const double diag = model.diagonal_mm();
    const double depth_step_mm = 0.5 * depth_scale * p_cam.norm() / p_cam.z();
    return 1e-3 + depth_step_mm / diag + 1.0 / 65535.0;
}

NocsComparison compare_nocs_with_depth(const NocsPngImage& nocs, const DepthImage& depth,
                                       const MaskImage& mask_visib, const Mat3& K,
                                       double depth_scale, const RigidTransform& cam_from_model,
                                       const ObjectInfo& model, int keep_worst) {
    NocsComparison result;
    const RigidTransform model_from_cam = cam_from_model.inverse();
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            if (!mask_visib.at(x, y) || depth.at(x, y) == 0) continue;
            const Vec3 p_cam = back_project_pixel_centre(K, x, y, depth.at(x, y) * depth_scale);
            const Vec3 want = nocs_of_model_point(model_from_cam * p_cam, model);
            const Vec3 got(nocs.at(x, y, 0), nocs.at(x, y, 1), nocs.at(x, y, 2));
            const double error = (got / 65535.0 - want).norm();
            const double tolerance = nocs_tolerance(p_cam, depth_scale, model);
            ++result.compared;
            // Written as !(≤) so a NaN error counts as bad.
            if (!(error <= tolerance)) {
                ++result.bad;
                result.worst.push_back({x, y, error, tolerance});
                std::sort(result.worst.begin(), result.worst.end(),
                          [](const NocsPixelError& a, const NocsPixelError& b) {
                              return a.error > b.error;
                          });
                if (int(result.worst.size()) > keep_worst) result.worst.pop_back();
            }
        }
    return result;
}

}  // namespace ov9d
