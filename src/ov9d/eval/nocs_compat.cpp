#include "ov9d/eval/nocs_compat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>
#include <tuple>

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

NocsCompatReport nocs_compat_report(const EvalInput& input) {
    NocsCompatReport r;
    for (int i = 0; i <= 100; ++i) r.iou_thresholds.push_back(i / 100.0);
    const std::size_t n_iou = r.iou_thresholds.size(), n_deg = r.degree_thresholds.size(),
                      n_cm = r.cm_thresholds.size();
    // Per category, accumulated over images: each prediction's score and whether it matched.
    struct Accum {
        int n_gt = 0;
        std::vector<double> scores;
        std::vector<std::vector<bool>> iou_matched;  // [threshold][pred]
        int pose_n_gt = 0;
        std::vector<double> pose_scores;
        std::vector<std::vector<std::vector<bool>>> pose_matched;  // [deg][cm][pred]
    };
    std::map<std::string, Accum> acc;
    // Group instances by image.
    std::map<std::tuple<std::string, std::string, int>, std::vector<const EvalInstance*>> images;
    for (const EvalInstance& e : input.instances) images[{e.split, e.scene, e.im_id}].push_back(&e);
    for (const auto& [key, instances] : images) {
        std::map<std::string, std::vector<const EvalInstance*>> by_category;
        for (const EvalInstance* e : instances) by_category[e->category].push_back(e);
        for (const auto& [category, gts] : by_category) {
            Accum& a = acc[category];
            if (a.iou_matched.empty()) {
                a.iou_matched.resize(n_iou);
                a.pose_matched.assign(n_deg, std::vector<std::vector<bool>>(n_cm));
            }
            std::vector<const EvalInstance*> preds;  // the posed ones, by score, high first
            for (const EvalInstance* e : gts)
                if (e->posed) preds.push_back(e);
            std::stable_sort(preds.begin(), preds.end(),
                             [](auto* x, auto* y) { return x->score > y->score; });
            const std::size_t np = preds.size(), ng = gts.size();
            a.n_gt += int(ng);
            std::vector<std::vector<double>> iou(np, std::vector<double>(ng));
            for (std::size_t i = 0; i < np; ++i)
                for (std::size_t j = 0; j < ng; ++j)
                    iou[i][j] =
                        nocs_compat_iou(preds[i]->pred, gts[j]->gt,
                                        gts[j]->symmetry_class == SymmetryClass::Continuous);
            std::vector<int> pose_pred_ok, pose_gt_ok;  // matched at IoU > 0.1
            for (std::size_t s = 0; s < n_iou; ++s) {
                std::vector<int> gt_match(ng, -1), pred_match(np, -1);
                for (std::size_t i = 0; i < np; ++i) {
                    std::vector<std::size_t> order(ng);
                    std::iota(order.begin(), order.end(), 0);
                    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
                        return iou[i][x] < iou[i][y];
                    });
                    std::reverse(order.begin(), order.end());
                    for (std::size_t j : order) {
                        if (gt_match[j] > -1) continue;
                        if (iou[i][j] < r.iou_thresholds[s]) break;
                        if (iou[i][j] > r.iou_thresholds[s]) {
                            gt_match[j] = int(i);
                            pred_match[i] = int(j);
                            break;
                        }
                    }
                }
                for (std::size_t i = 0; i < np; ++i) a.iou_matched[s].push_back(pred_match[i] > -1);
                if (s == 10) {  // IoU 0.1: the matches the pose metrics use
                    for (std::size_t i = 0; i < np; ++i)
                        if (pred_match[i] > -1) pose_pred_ok.push_back(int(i));
                    for (std::size_t j = 0; j < ng; ++j)
                        if (gt_match[j] > -1) pose_gt_ok.push_back(int(j));
                }
            }
            for (std::size_t i = 0; i < np; ++i) a.scores.push_back(preds[i]->score);
            // Poses, among the IoU-matched predictions and ground truths.
            a.pose_n_gt += int(pose_gt_ok.size());
            std::vector<std::vector<std::array<double, 2>>> err(
                pose_pred_ok.size(), std::vector<std::array<double, 2>>(pose_gt_ok.size()));
            for (std::size_t i = 0; i < pose_pred_ok.size(); ++i)
                for (std::size_t j = 0; j < pose_gt_ok.size(); ++j)
                    err[i][j] =
                        nocs_compat_rt_error(preds[pose_pred_ok[i]]->pred, gts[pose_gt_ok[j]]->gt,
                                             gts[pose_gt_ok[j]]->symmetry_class);
            for (std::size_t d = 0; d < n_deg; ++d)
                for (std::size_t c = 0; c < n_cm; ++c) {
                    std::vector<int> gt_match(pose_gt_ok.size(), -1);
                    for (std::size_t i = 0; i < pose_pred_ok.size(); ++i) {
                        std::vector<std::size_t> order(pose_gt_ok.size());
                        std::iota(order.begin(), order.end(), 0);
                        std::stable_sort(
                            order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
                                return err[i][x][0] + err[i][x][1] < err[i][y][0] + err[i][y][1];
                            });
                        bool matched = false;
                        for (std::size_t j : order) {
                            if (gt_match[j] > -1) continue;
                            // NaN errors fail both comparisons, so they never match.
                            if (!(err[i][j][0] <= r.degree_thresholds[d]) ||
                                !(err[i][j][1] <= r.cm_thresholds[c]))
                                continue;
                            gt_match[j] = int(i);
                            matched = true;
                            break;
                        }
                        a.pose_matched[d][c].push_back(matched);
                    }
                }
            for (int i : pose_pred_ok) a.pose_scores.push_back(preds[i]->score);
        }
    }
    r.mean_iou_ap.assign(n_iou, 0.0);
    r.mean_pose_ap.assign(n_deg, std::vector<double>(n_cm, 0.0));
    for (auto& [category, a] : acc) {
        std::vector<double>& ap = r.iou_ap[category];
        for (std::size_t s = 0; s < n_iou; ++s) {
            ap.push_back(nocs_compat_voc_ap(a.iou_matched[s], a.scores, a.n_gt));
            r.mean_iou_ap[s] += ap.back() / double(acc.size());
        }
        auto& pap = r.pose_ap[category];
        pap.assign(n_deg, std::vector<double>(n_cm, 0.0));
        for (std::size_t d = 0; d < n_deg; ++d)
            for (std::size_t c = 0; c < n_cm; ++c) {
                pap[d][c] = nocs_compat_voc_ap(a.pose_matched[d][c], a.pose_scores, a.pose_n_gt);
                r.mean_pose_ap[d][c] += pap[d][c] / double(acc.size());
            }
    }
    return r;
}

Json nocs_compat_json(const NocsCompatReport& r) {
    auto clean = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
    auto pose_json = [&](const std::vector<std::vector<double>>& ap) {
        Json j = Json::object();
        for (std::size_t d = 0; d < r.degree_thresholds.size(); ++d)
            for (std::size_t c = 0; c < r.cm_thresholds.size(); ++c) {
                char key[32];
                std::snprintf(key, sizeof key, "%g°%gcm", r.degree_thresholds[d],
                              r.cm_thresholds[c]);
                j[key] = clean(ap[d][c]);
            }
        return j;
    };
    auto iou_json = [&](const std::vector<double>& ap) {
        Json a = Json::array();
        for (double v : ap) a.push_back(clean(v));
        return Json{{"IoU25", clean(ap[25])},
                    {"IoU50", clean(ap[50])},
                    {"IoU75", clean(ap[75])},
                    {"curve", a}};
    };
    Json j = Json::object();
    j["iou_thresholds"] = r.iou_thresholds;
    j["mean"] = {{"iou_ap", iou_json(r.mean_iou_ap)}, {"pose_ap", pose_json(r.mean_pose_ap)}};
    j["categories"] = Json::object();
    for (const auto& [c, ap] : r.iou_ap)
        j["categories"][c] = {{"iou_ap", iou_json(ap)}, {"pose_ap", pose_json(r.pose_ap.at(c))}};
    return j;
}

std::string nocs_compat_markdown(const NocsCompatReport& r) {
    std::ostringstream out;
    out << "## NOCS_CVPR2019 utils.py compatibility (--compat nocs)\n\n"
           "VOC AP in %, its IoU and pose error formulas and greedy matching (README: the "
           "differences).\n\n| category | IoU25 | IoU50 | IoU75 | 5°5cm | 10°5cm | 10°10cm | "
           "15°15cm |\n"
           "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    auto row = [&](const std::string& name, const std::vector<double>& iou,
                   const std::vector<std::vector<double>>& pose) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "| %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n",
                      name.c_str(), 100 * iou[25], 100 * iou[50], 100 * iou[75], 100 * pose[0][0],
                      100 * pose[1][0], 100 * pose[1][1], 100 * pose[2][2]);
        out << buf;
    };
    for (const auto& [c, ap] : r.iou_ap) row(c, ap, r.pose_ap.at(c));
    row("**mean**", r.mean_iou_ap, r.mean_pose_ap);
    return out.str();
}

}  // namespace ov9d
