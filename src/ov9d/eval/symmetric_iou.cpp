#include "ov9d/eval/symmetric_iou.h"

#include <algorithm>
#include <cmath>

namespace ov9d {
namespace {

Pose9D compose(const Pose9D& box, const RigidTransform& S) {
    Pose9D out = box;
    out.R = box.R * S.R;
    out.t = box.R * S.t + box.t;
    return out;
}

}  // namespace

double symmetric_iou(const SymmetryModel& sym, const Pose9D& gt, const Pose9D& pred, IouKind kind) {
    double best = 0;
    for (const RigidTransform& S : sym.discrete) {
        const Pose9D copy = compose(gt, S);
        if (!sym.continuous) {
            best = std::max(best, box_iou(copy, pred, kind));
            continue;
        }
        // Rotation by phi about the axis through the offset: x ↦ Rot·(x − o) + o.
        auto iou_at = [&](double phi) {
            const Mat3 rot = axis_angle(sym.axis, phi);
            return box_iou(compose(copy, {rot, sym.offset - rot * sym.offset}), pred, kind);
        };
        // About one of the box's own axes the box repeats every half turn.
        const bool box_axis = sym.axis.cwiseAbs().maxCoeff() > 1 - 1e-9;
        const double span = box_axis ? M_PI : 2 * M_PI;
        constexpr int kSteps = 12;
        double best_phi = 0, best_here = -1;
        for (int i = 0; i < kSteps; ++i) {
            const double phi = span * i / kSteps;
            const double v = iou_at(phi);
            if (v > best_here) best_here = v, best_phi = phi;
        }
        if (best_here > 0) {
            // Golden-section search over the steps around the best sample: 24 steps shrink
            // them to 1e-5 of their width (the overlap falls linearly off its peak, so the
            // IoU is then within ~1e-6).
            const double g = (std::sqrt(5.0) - 1) / 2;
            double a = best_phi - span / kSteps, b = best_phi + span / kSteps;
            double c = b - g * (b - a), d = a + g * (b - a);
            double fc = iou_at(c), fd = iou_at(d);
            for (int it = 0; it < 24; ++it) {
                if (fc > fd) {
                    b = d, d = c, fd = fc;
                    c = b - g * (b - a), fc = iou_at(c);
                } else {
                    a = c, c = d, fc = fd;
                    d = a + g * (b - a), fd = iou_at(d);
                }
            }
            best_here = std::max({best_here, fc, fd});
        }
        best = std::max(best, best_here);
    }
    return best;
}

}  // namespace ov9d
