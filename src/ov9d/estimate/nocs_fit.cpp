#include "ov9d/estimate/nocs_fit.h"

#include <cmath>

#include "ov9d/estimate/point_spread.h"

namespace ov9d {

InstanceFit fit_nocs(const std::vector<Vec3>& nocs01, const std::vector<Vec3>& points_cam_mm,
                     const RansacOptions& options, std::uint64_t rng_key) {
    const int n = int(points_cam_mm.size());
    if (n < 3)
        return InstanceFit::failure(
            FitStatus::TooFewPoints,
            "fewer than 3 points with depth and NOCS (" + std::to_string(n) + ")", n);
    std::vector<Vec3> src(nocs01.size());
    for (std::size_t i = 0; i < src.size(); ++i) src[i] = nocs01[i] - Vec3::Constant(0.5);
    const PointSpread dst_spread = point_spread(points_cam_mm);
    if (!dst_spread.finite)
        return InstanceFit::failure(FitStatus::DegeneratePoints, "non-finite points", n);
    if (dst_spread.collinear())
        return InstanceFit::failure(FitStatus::DegeneratePoints, "all points are collinear", n);
    if (point_spread(src).collinear())
        return InstanceFit::failure(FitStatus::DegeneratePoints, "all NOCS values are collinear",
                                    n);

    Rng rng(rng_key);
    const RansacResult r = ransac_similarity(src, points_cam_mm, options, rng);
    if (!r.ok()) return InstanceFit::failure(r.status, r.detail, n);

    // The extents come from the inliers' depth points brought into the fitted model frame,
    // not from their NOCS: the depth is what was measured, the NOCS carries the network's noise
    // (an inlier's NOCS may be off by up to the threshold, which would inflate a thin axis).
    const SimilarityTransform& cam_from_nocs = r.dst_from_src;
    const Mat3 Rt = cam_from_nocs.R.transpose();
    Vec3 half = Vec3::Zero();
    for (int i : r.inliers)
        half = half.cwiseMax((Rt * (points_cam_mm[i] - cam_from_nocs.t)).cwiseAbs());
    InstanceFit fit = InstanceFit::success();
    fit.pose.R = r.dst_from_src.R;
    fit.pose.t = r.dst_from_src.t;
    fit.pose.size = 2.0 * half;
    fit.nocs_scale_mm = cam_from_nocs.s;
    fit.points = n;
    fit.inliers = int(r.inliers.size());
    fit.score = double(fit.inliers) / n;
    return fit;
}

}  // namespace ov9d
