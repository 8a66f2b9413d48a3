// utils.py's evaluation loop over the formulas of nocs_compat.cpp, in its steps: per image and
// category, the greedy 3D IoU matching (compute_3d_matches), the pose matching among the
// IoU-matched (compute_RT_matches), then VOC AP over the matches of all images
// (compute_ap_from_matches_scores); the report's JSON and Markdown.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include "ov9d/eval/nocs_compat.h"

namespace ov9d {
namespace {

// utils.py's iou_pose_thres: the pose metrics see the matches made at this 3D IoU.
constexpr double kPoseIouThreshold = 0.1;

// The index of `value` in a threshold list, found by value (as utils.py's
// iou_thres_list.index(iou_pose_thres)): i / 100.0 is the double nearest i/100, the literal's.
std::size_t threshold_index(const std::vector<double>& thresholds, double value) {
    const auto at = std::find(thresholds.begin(), thresholds.end(), value);
    if (at == thresholds.end()) throw std::logic_error("no threshold " + std::to_string(value));
    return std::size_t(at - thresholds.begin());
}

// One image's instances of one category: its ground truths, and as predictions the posed ones
// among them by score, high first.
struct ImageCategory {
    std::vector<const EvalInstance*> gts, preds;
};

ImageCategory image_category(const std::vector<const EvalInstance*>& gts) {
    ImageCategory ic;
    ic.gts = gts;
    for (const EvalInstance* e : gts)
        if (e->posed) ic.preds.push_back(e);
    std::stable_sort(ic.preds.begin(), ic.preds.end(),
                     [](auto* x, auto* y) { return x->score > y->score; });
    return ic;
}

enum class Order { Ascending, Descending };

// Indices 0…n−1 by `value`, as np.argsort(value) (ascending) or np.argsort(value)[::-1]
// (descending): a stable ascending sort, reversed for descending.
template <class Value>
std::vector<std::size_t> argsort(std::size_t n, Value value, Order order_by) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return value(x) < value(y); });
    if (order_by == Order::Descending) std::reverse(order.begin(), order.end());
    return order;
}

// compute_3d_matches: per threshold, each prediction (in score order) takes the ground truth of
// highest IoU not yet taken, if its IoU is strictly above the threshold; -1 for none.
struct IouMatches {
    std::vector<std::vector<int>> pred_match;  // [threshold][pred] → gt
    std::vector<std::vector<int>> gt_match;    // [threshold][gt] → pred
};

IouMatches match_by_iou(const ImageCategory& ic, const std::vector<double>& thresholds) {
    const std::size_t np = ic.preds.size(), ng = ic.gts.size();
    std::vector<std::vector<double>> iou(np, std::vector<double>(ng));
    std::vector<std::vector<std::size_t>> order(np);
    for (std::size_t i = 0; i < np; ++i) {
        for (std::size_t j = 0; j < ng; ++j)
            iou[i][j] = nocs_compat_iou(ic.preds[i]->pred, ic.gts[j]->gt,
                                        ic.gts[j]->symmetry_class == SymmetryClass::Continuous);
        order[i] = argsort(
            ng, [&](std::size_t j) { return iou[i][j]; }, Order::Descending);
    }
    IouMatches m;
    for (const double threshold : thresholds) {
        std::vector<int> gt_match(ng, -1), pred_match(np, -1);
        for (std::size_t i = 0; i < np; ++i)
            for (std::size_t j : order[i]) {
                if (gt_match[j] > -1) continue;
                if (iou[i][j] < threshold) break;
                if (iou[i][j] > threshold) {
                    gt_match[j] = int(i);
                    pred_match[i] = int(j);
                    break;
                }
            }
        m.pred_match.push_back(std::move(pred_match));
        m.gt_match.push_back(std::move(gt_match));
    }
    return m;
}

// The indices whose match is set.
std::vector<int> matched(const std::vector<int>& match) {
    std::vector<int> out;
    for (std::size_t k = 0; k < match.size(); ++k)
        if (match[k] > -1) out.push_back(int(k));
    return out;
}

// compute_RT_matches among the predictions and ground truths matched at kPoseIouThreshold: per
// degree and cm threshold, each prediction (in score order) takes the ground truth not yet taken
// of smallest degrees + cm within both thresholds. Whether each prediction matched:
// [degree][cm][pred].
std::vector<std::vector<std::vector<bool>>> match_by_pose(const ImageCategory& ic,
                                                          const std::vector<int>& preds,
                                                          const std::vector<int>& gts,
                                                          const NocsCompatReport& r) {
    std::vector<std::vector<std::array<double, 2>>> err(
        preds.size(), std::vector<std::array<double, 2>>(gts.size()));
    std::vector<std::vector<std::size_t>> order(preds.size());
    for (std::size_t i = 0; i < preds.size(); ++i) {
        for (std::size_t j = 0; j < gts.size(); ++j)
            err[i][j] = nocs_compat_rt_error(ic.preds[preds[i]]->pred, ic.gts[gts[j]]->gt,
                                             ic.gts[gts[j]]->symmetry_class);
        order[i] = argsort(
            gts.size(), [&](std::size_t j) { return err[i][j][0] + err[i][j][1]; },
            Order::Ascending);
    }
    std::vector<std::vector<std::vector<bool>>> out(
        r.degree_thresholds.size(), std::vector<std::vector<bool>>(r.cm_thresholds.size()));
    for (std::size_t d = 0; d < r.degree_thresholds.size(); ++d)
        for (std::size_t c = 0; c < r.cm_thresholds.size(); ++c) {
            std::vector<int> gt_match(gts.size(), -1);
            for (std::size_t i = 0; i < preds.size(); ++i) {
                bool found = false;
                for (std::size_t j : order[i]) {
                    if (gt_match[j] > -1) continue;
                    // NaN errors fail both comparisons, so they never match.
                    if (!(err[i][j][0] <= r.degree_thresholds[d]) ||
                        !(err[i][j][1] <= r.cm_thresholds[c]))
                        continue;
                    gt_match[j] = int(i);
                    found = true;
                    break;
                }
                out[d][c].push_back(found);
            }
        }
    return out;
}

// One category's matches over all images, in image order then score order: what VOC AP needs.
struct CategoryMatches {
    int n_gt = 0;
    std::vector<double> scores;
    std::vector<std::vector<bool>> iou_matched;  // [threshold][pred]
    int pose_n_gt = 0;
    std::vector<double> pose_scores;
    std::vector<std::vector<std::vector<bool>>> pose_matched;  // [degree][cm][pred]
};

void add_image(const ImageCategory& ic, const NocsCompatReport& r, std::size_t pose_iou_index,
               CategoryMatches* a) {
    if (a->iou_matched.empty()) {
        a->iou_matched.resize(r.iou_thresholds.size());
        a->pose_matched.assign(r.degree_thresholds.size(),
                               std::vector<std::vector<bool>>(r.cm_thresholds.size()));
    }
    a->n_gt += int(ic.gts.size());
    const IouMatches iou = match_by_iou(ic, r.iou_thresholds);
    for (std::size_t s = 0; s < r.iou_thresholds.size(); ++s)
        for (int m : iou.pred_match[s]) a->iou_matched[s].push_back(m > -1);
    for (const EvalInstance* p : ic.preds) a->scores.push_back(p->score);

    const std::vector<int> pose_preds = matched(iou.pred_match[pose_iou_index]);
    const std::vector<int> pose_gts = matched(iou.gt_match[pose_iou_index]);
    a->pose_n_gt += int(pose_gts.size());
    const auto pose = match_by_pose(ic, pose_preds, pose_gts, r);
    for (std::size_t d = 0; d < pose.size(); ++d)
        for (std::size_t c = 0; c < pose[d].size(); ++c)
            a->pose_matched[d][c].insert(a->pose_matched[d][c].end(), pose[d][c].begin(),
                                         pose[d][c].end());
    for (int i : pose_preds) a->pose_scores.push_back(ic.preds[i]->score);
}

// Each category's matches, its instances grouped by image (split, scene, im_id).
std::map<std::string, CategoryMatches> match_categories(const EvalInput& input,
                                                        const NocsCompatReport& r,
                                                        std::size_t pose_iou_index) {
    std::map<std::tuple<std::string, std::string, int>, std::vector<const EvalInstance*>> images;
    for (const EvalInstance& e : input.instances) images[{e.split, e.scene, e.im_id}].push_back(&e);
    std::map<std::string, CategoryMatches> categories;
    for (const auto& [key, instances] : images) {
        std::map<std::string, std::vector<const EvalInstance*>> by_category;
        for (const EvalInstance* e : instances) by_category[e->category].push_back(e);
        for (const auto& [category, gts] : by_category)
            add_image(image_category(gts), r, pose_iou_index, &categories[category]);
    }
    return categories;
}

// VOC AP per category and threshold, and the mean over categories.
void accumulate_ap(const std::map<std::string, CategoryMatches>& categories, NocsCompatReport* r) {
    const std::size_t n_iou = r->iou_thresholds.size(), n_deg = r->degree_thresholds.size(),
                      n_cm = r->cm_thresholds.size();
    r->mean_iou_ap.assign(n_iou, 0.0);
    r->mean_pose_ap.assign(n_deg, std::vector<double>(n_cm, 0.0));
    for (const auto& [category, a] : categories) {
        std::vector<double>& ap = r->iou_ap[category];
        for (std::size_t s = 0; s < n_iou; ++s) {
            ap.push_back(nocs_compat_voc_ap(a.iou_matched[s], a.scores, a.n_gt));
            r->mean_iou_ap[s] += ap.back() / double(categories.size());
        }
        auto& pap = r->pose_ap[category];
        pap.assign(n_deg, std::vector<double>(n_cm, 0.0));
        for (std::size_t d = 0; d < n_deg; ++d)
            for (std::size_t c = 0; c < n_cm; ++c) {
                pap[d][c] = nocs_compat_voc_ap(a.pose_matched[d][c], a.pose_scores, a.pose_n_gt);
                r->mean_pose_ap[d][c] += pap[d][c] / double(categories.size());
            }
    }
}

}  // namespace

NocsCompatReport nocs_compat_report(const EvalInput& input) {
    NocsCompatReport r;
    for (int i = 0; i <= 100; ++i) r.iou_thresholds.push_back(i / 100.0);
    const std::size_t pose_iou = threshold_index(r.iou_thresholds, kPoseIouThreshold);
    accumulate_ap(match_categories(input, r, pose_iou), &r);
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
        auto at = [&](double iou) { return clean(ap[threshold_index(r.iou_thresholds, iou)]); };
        return Json{{"IoU25", at(0.25)}, {"IoU50", at(0.50)}, {"IoU75", at(0.75)}, {"curve", a}};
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
        auto at_iou = [&](double t) { return 100 * iou[threshold_index(r.iou_thresholds, t)]; };
        auto at_pose = [&](double degrees, double cm) {
            return 100 * pose[threshold_index(r.degree_thresholds, degrees)]
                             [threshold_index(r.cm_thresholds, cm)];
        };
        char buf[256];
        std::snprintf(buf, sizeof buf, "| %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n",
                      name.c_str(), at_iou(0.25), at_iou(0.50), at_iou(0.75), at_pose(5, 5),
                      at_pose(10, 5), at_pose(10, 10), at_pose(15, 15));
        out << buf;
    };
    for (const auto& [c, ap] : r.iou_ap) row(c, ap, r.pose_ap.at(c));
    row("**mean**", r.mean_iou_ap, r.mean_pose_ap);
    return out.str();
}

}  // namespace ov9d
