#include "ov9d/eval/nocs_compat.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ov9d {
namespace {

// utils.py's get_3d_bbox corner order, as a 3×8 array (rows x, y, z).
Eigen::Matrix<double, 3, 8> nocs_corners(const Pose9D& box) {
    static const int signs[8][3] = {{1, 1, 1},  {1, 1, -1},  {-1, 1, 1},  {-1, 1, -1},
                                    {1, -1, 1}, {1, -1, -1}, {-1, -1, 1}, {-1, -1, -1}};
    Eigen::Matrix<double, 3, 8> c;
    for (int i = 0; i < 8; ++i)
        c.col(i) = box.R * Vec3(signs[i][0] * box.size.x() / 2, signs[i][1] * box.size.y() / 2,
                                signs[i][2] * box.size.z() / 2) +
                   box.t;
    return c;
}

double asymmetric_iou(const Pose9D& a, const Pose9D& b) {
    const Eigen::Matrix<double, 3, 8> ca = nocs_corners(a), cb = nocs_corners(b);
    // np.amax(bbox_3d, axis=0) of a 3×8 array: 8 values, one per corner.
    const Eigen::Matrix<double, 1, 8> amax = ca.colwise().maxCoeff(),
                                      amin = ca.colwise().minCoeff();
    const Eigen::Matrix<double, 1, 8> bmax = cb.colwise().maxCoeff(),
                                      bmin = cb.colwise().minCoeff();
    const Eigen::Matrix<double, 1, 8> omax = amax.cwiseMin(bmax), omin = amin.cwiseMax(bmin);
    const double inter = (omax - omin).minCoeff() < 0 ? 0.0 : (omax - omin).prod();
    const double uni = (amax - amin).prod() + (bmax - bmin).prod() - inter;
    return inter / uni;  // as numpy: 0/0 is NaN
}

double arccos_unclipped(double x) {
    return std::acos(x);
}  // NaN outside [−1, 1], as numpy

}  // namespace

double nocs_compat_iou(const Pose9D& pred, const Pose9D& gt, bool symmetric) {
    if (!symmetric) return asymmetric_iou(pred, gt);
    double best = 0;  // max_iou = 0; max(max_iou, x) keeps 0 when x is NaN, as Python's max
    for (int i = 0; i < 20; ++i) {
        const double theta = 2 * M_PI * i / 20.0;
        Mat3 Ry;
        Ry << std::cos(theta), 0, std::sin(theta), 0, 1, 0, -std::sin(theta), 0, std::cos(theta);
        Pose9D rotated = pred;
        rotated.R = pred.R * Ry;
        const double v = asymmetric_iou(rotated, gt);
        if (v > best) best = v;
    }
    return best;
}

std::array<double, 2> nocs_compat_rt_error(const Pose9D& pred, const Pose9D& gt,
                                           SymmetryClass symmetry) {
    // As utils.py: R / cbrt(det R) (its RTs carry the NOCS scale), which also moves the
    // rounding of a rotation's entries.
    const Mat3 R1 = pred.R / std::cbrt(pred.R.determinant());
    const Mat3 R2 = gt.R / std::cbrt(gt.R.determinant());
    double theta;
    if (symmetry == SymmetryClass::Continuous) {
        const Vec3 y1 = R1.col(1), y2 = R2.col(1);
        theta = arccos_unclipped(y1.dot(y2) / (y1.norm() * y2.norm()));
    } else if (symmetry == SymmetryClass::Discrete) {
        const Mat3 flip = Vec3(-1, 1, -1).asDiagonal();
        const double a = arccos_unclipped(((R1 * R2.transpose()).trace() - 1) / 2);
        const double b = arccos_unclipped(((R1 * flip * R2.transpose()).trace() - 1) / 2);
        theta = std::isnan(a) || std::isnan(b) ? std::numeric_limits<double>::quiet_NaN()
                                               : std::min(a, b);  // np.min propagates NaN
    } else {
        theta = arccos_unclipped(((R1 * R2.transpose()).trace() - 1) / 2);
    }
    return {theta * 180 / M_PI, (pred.t - gt.t).norm() / 10};
}

double nocs_compat_voc_ap(const std::vector<bool>& pred_matched,
                          const std::vector<double>& pred_scores, int n_gt) {
    std::vector<std::size_t> order(pred_scores.size());
    std::iota(order.begin(), order.end(), 0);
    // np.argsort(scores)[::-1]: ascending quicksort order reversed; stable ascending, reversed,
    // gives the same order for distinct scores.
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return pred_scores[a] < pred_scores[b]; });
    std::reverse(order.begin(), order.end());
    const std::size_t n = order.size();
    std::vector<double> precisions(n + 2, 0.0), recalls(n + 2, 0.0);
    int tp = 0;
    for (std::size_t i = 0; i < n; ++i) {
        tp += pred_matched[order[i]];
        precisions[i + 1] = double(tp) / double(i + 1);
        // utils.py computes recalls in float32 (astype(np.float32) / len), then pads them
        // into a float64 array; n_gt = 0 gives inf or NaN, as numpy does.
        recalls[i + 1] = double(float(tp) / float(n_gt));
    }
    recalls[n + 1] = 1;
    for (std::size_t i = n + 1; i-- > 0;)
        precisions[i] = std::max(precisions[i], precisions[i + 1]);
    double ap = 0;
    for (std::size_t i = 1; i < n + 2; ++i)
        if (recalls[i - 1] != recalls[i]) ap += (recalls[i] - recalls[i - 1]) * precisions[i];
    return ap;
}

}  // namespace ov9d
