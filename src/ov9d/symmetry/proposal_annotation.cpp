#include "ov9d/symmetry/proposal_annotation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace ov9d {
namespace {

// Scores to 5 significant digits: enough to compare, and files that diff cleanly.
double rounded(double v) {
    if (v == 0 || !std::isfinite(v)) return 0;
    const double scale = std::pow(10.0, 4 - std::floor(std::log10(std::abs(v))));
    return std::round(v * scale) / scale;
}

std::string describe(const SymmetryProposal& p) {
    std::ostringstream s;
    if (p.axes.empty()) return "no rotation maps the surface onto itself";
    for (size_t i = 0; i < p.axes.size(); ++i) {
        const SymmetryAxisFinding& a = p.axes[i];
        if (i) s << "; ";
        s << (a.continuous() ? std::string("continuous") : std::to_string(a.order) + "-fold")
          << (a.approximate ? " (approximately)" : "") << " about [" << rounded(a.axis.x()) << ", "
          << rounded(a.axis.y()) << ", " << rounded(a.axis.z()) << "]"
          << (a.texture_breaks ? ", broken by the texture" : "");
    }
    return s.str();
}

// Micrometres and 1e-9 of a unit axis are below any scan's precision; what rounding leaves
// below them is noise in the file. Through decimal text, so the file prints the short number.
Vec3 cleaned(const Vec3& v, int decimals) {
    Vec3 out;
    for (int i = 0; i < 3; ++i) {
        char text[64];
        std::snprintf(text, sizeof text, "%.*f", decimals, v[i]);
        out[i] = std::strtod(text, nullptr) + 0.0;  // + 0.0: no "-0"
    }
    return out;
}

}  // namespace

SymmetryAnnotation annotation_from_proposal(const std::string& name, const SymmetryProposal& p,
                                            const std::string& by, const std::string& at) {
    SymmetryAnnotation a;
    a.name = name;
    for (RigidTransform T : p.symmetries_discrete) {
        T.t = cleaned(T.t, 6);
        a.symmetries_discrete.push_back(T);
    }
    for (const ContinuousSymmetry& s : p.symmetries_continuous)
        a.symmetries_continuous.push_back({cleaned(s.axis, 9), cleaned(s.offset, 6)});
    a.approximate = p.approximate;
    a.status = AnnotationStatus::Proposed;
    a.status_by = by;
    a.status_at = at;
    a.note = "proposed: " + describe(p);
    ProposalRecord record;
    for (const SymmetryAxisFinding& f : p.axes)
        record.axes.push_back({cleaned(f.axis, 9), cleaned(p.centroid_mm, 6), f.order,
                               rounded(std::max(0.0, f.score.shape)), rounded(f.score.far),
                               rounded(f.score.color), f.approximate, f.texture_breaks});
    record.texture_breaks = p.texture_breaks;
    record.nearest_rejected_shape = rounded(p.nearest_rejected.shape);
    record.shape_floor = rounded(p.shape_floor);
    record.by = by;
    a.proposal = record;
    return a;
}

}  // namespace ov9d
