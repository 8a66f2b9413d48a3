#include "ov9d/core/object_info.h"

#include <cmath>

#include "ov9d/core/error.h"

namespace ov9d {

const char* symmetry_class_name(SymmetryClass c) {
    switch (c) {
        case SymmetryClass::None:
            return "none";
        case SymmetryClass::Discrete:
            return "discrete";
        case SymmetryClass::Continuous:
            return "continuous";
    }
    return "none";
}

const char* symmetry_class_short_name(SymmetryClass c) {
    switch (c) {
        case SymmetryClass::None:
            return "NS";
        case SymmetryClass::Discrete:
            return "DS";
        case SymmetryClass::Continuous:
            return "CS";
    }
    return "NS";
}

SymmetryClass parse_symmetry_class(const std::string& name) {
    if (name == "none" || name == "NS") return SymmetryClass::None;
    if (name == "discrete" || name == "DS") return SymmetryClass::Discrete;
    if (name == "continuous" || name == "CS") return SymmetryClass::Continuous;
    throw Error("",
                "unknown symmetry class '" + name + "' (expected none, discrete or continuous)");
}

SymmetryClass ObjectInfo::symmetry_class() const {
    if (!symmetries_continuous.empty()) return SymmetryClass::Continuous;
    if (!symmetries_discrete.empty()) return SymmetryClass::Discrete;
    return SymmetryClass::None;
}

std::vector<RigidTransform> symmetry_transformations(const ObjectInfo& info, double max_step_rad) {
    if (!(max_step_rad > 0.0) || !std::isfinite(max_step_rad))
        throw Error("", "symmetry discretisation step must be a positive number");

    std::vector<RigidTransform> discrete{RigidTransform::identity()};
    discrete.insert(discrete.end(), info.symmetries_discrete.begin(),
                    info.symmetries_discrete.end());

    std::vector<RigidTransform> continuous;
    for (const ContinuousSymmetry& sym : info.symmetries_continuous) {
        const int steps = static_cast<int>(std::ceil(M_PI / max_step_rad));
        const double step = 2.0 * M_PI / steps;
        for (int i = 0; i < steps; ++i) {
            Mat3 R = axis_angle(sym.axis, i * step);
            // Rotation about the axis through `offset`: p ↦ R (p − o) + o.
            continuous.push_back({R, sym.offset - R * sym.offset});
        }
    }
    if (continuous.empty()) return discrete;

    std::vector<RigidTransform> combined;
    combined.reserve(discrete.size() * continuous.size());
    for (const RigidTransform& d : discrete)
        for (const RigidTransform& c : continuous) combined.push_back(c * d);
    return combined;
}

}  // namespace ov9d
