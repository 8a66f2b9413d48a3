// Which length unit a mesh is read in: the one its file declares, or one given explicitly (the
// CLI's --unit, the manifest's unit / scale_to_mm), which wins with a warning where they differ.
#pragma once

#include <optional>
#include <string>

#include "ov9d/mesh/mesh.h"

namespace ov9d {

// A unit given by the user, not by the file.
struct UnitRequest {
    std::optional<double> mm_per_unit;  // empty: not given
    // Where it was given, as the user would recognise it: "--unit m", "--scale-to-mm",
    // "manifest unit", "manifest scale_to_mm".
    std::string source;
};

struct UnitChoice {
    double mm_per_unit = 1.0;  // applied to the file's coordinates
    std::string label;         // "m", or "15 mm/unit" for a scale without a unit's name
    std::string reason;        // "glTF: metres by specification", "default; OBJ declares none"
    MeshUnit declared;         // what the file said, for reports
    std::string warning;       // non-empty where an explicit unit overrides a declared one

    // "unit: m (glTF: metres by specification)", "scale 15 mm/unit (manifest scale_to_mm)".
    std::string description() const;
};

// An explicit unit wins; without one, the declared unit; without either, millimetres. The
// warning is left to the caller (it names the file). Two scales within a relative 1e-6 count as
// the same unit.
UnitChoice choose_unit(const MeshUnit& declared, const UnitRequest& explicit_unit);

// "mm", "cm", "m", "in", "ft" or "µm" for those scales (within 1e-6), else "".
std::string unit_name(double mm_per_unit);

// A scale read as a float (assimp's COLLADA and FBX values) back to the decimal it was written
// as: six significant digits, which every float holds exactly.
double round_to_float_digits(double value);

// Six significant digits, no trailing zeros: "0.01", "25.4", "1e-06".
std::string format_scale(double value);

}  // namespace ov9d
