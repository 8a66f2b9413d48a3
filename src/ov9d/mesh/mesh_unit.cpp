#include "ov9d/mesh/mesh_unit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ov9d {

namespace {

bool declares(const MeshUnit& unit) {
    return std::isfinite(unit.mm_per_unit) && unit.mm_per_unit > 0;
}

bool same_scale(double a, double b) {
    return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b));
}

std::string label_of(double mm_per_unit) {
    const std::string name = unit_name(mm_per_unit);
    return name.empty() ? format_scale(mm_per_unit) + " mm/unit" : name;
}

}  // namespace

std::string unit_name(double mm_per_unit) {
    static const struct {
        double mm_per_unit;
        const char* name;
    } kNames[] = {{0.001, "µm"}, {1, "mm"}, {10, "cm"}, {25.4, "in"}, {304.8, "ft"}, {1000, "m"}};
    for (const auto& n : kNames)
        if (same_scale(mm_per_unit, n.mm_per_unit)) return n.name;
    return "";
}

std::string format_scale(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

double round_to_float_digits(double value) {
    if (!std::isfinite(value)) return value;
    return std::strtod(format_scale(value).c_str(), nullptr);
}

std::string UnitChoice::description() const {
    const bool named = !unit_name(mm_per_unit).empty();
    return (named ? "unit: " : "scale ") + label + " (" + reason + ")";
}

UnitChoice choose_unit(const MeshUnit& declared, const UnitRequest& explicit_unit) {
    UnitChoice choice;
    choice.declared = declared;
    if (explicit_unit.mm_per_unit) {
        choice.mm_per_unit = *explicit_unit.mm_per_unit;
        choice.label = label_of(choice.mm_per_unit);
        if (!declares(declared)) {
            choice.reason = explicit_unit.source;
        } else if (same_scale(choice.mm_per_unit, declared.mm_per_unit)) {
            choice.reason = declared.source + "; " + explicit_unit.source + " agrees";
        } else {
            const std::string declared_label = label_of(declared.mm_per_unit);
            choice.reason = explicit_unit.source + "; the file declares " + declared_label + ": " +
                            declared.source;
            choice.warning = explicit_unit.source + " (" + format_scale(choice.mm_per_unit) +
                             " mm/unit) contradicts the unit the file declares, " + declared_label +
                             " (" + declared.source + "); using " +
                             format_scale(choice.mm_per_unit) + " mm/unit";
        }
        return choice;
    }
    if (declares(declared)) {
        choice.mm_per_unit = declared.mm_per_unit;
        choice.reason = declared.source;
    } else {
        choice.mm_per_unit = 1.0;
        choice.reason = declared.source.empty() ? "default" : "default; " + declared.source;
    }
    choice.label = label_of(choice.mm_per_unit);
    return choice;
}

}  // namespace ov9d
