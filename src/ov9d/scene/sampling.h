// Drawing the recipes' random quantities from one stream (core/rng.h): ranges, colours, whole
// numbers, points on shells, rotations uniform over SO(3). Each function draws a fixed number of
// values for a given recipe, so what follows it in the stream does not depend on the outcome.
#pragma once

#include <cstdint>

#include "ov9d/core/rng.h"
#include "ov9d/core/transform.h"
#include "ov9d/scene/recipe_fields.h"

namespace ov9d {

// Uniform in [r.lo, r.hi); a constant range draws nothing.
double draw(Rng& rng, const Range& r);
// Each channel as draw() does.
Vec3 draw(Rng& rng, const ColorRange& c);
// A whole number uniform in [r.lo, r.hi], both ends included (r holds whole numbers).
int draw_integer(Rng& rng, const Range& r);

// A point of a shell about the origin, z up: the radius uniform, the azimuth uniform in
// [0°, 360°), the elevation as `shell.sampling` says.
struct ShellPoint {
    double radius_mm = 0, elevation_deg = 0, azimuth_deg = 0;
    Vec3 direction = Vec3::UnitZ();  // unit; azimuth 0 is +x, 90° is +y

    Vec3 offset_mm() const { return radius_mm * direction; }
};
ShellPoint draw_shell_point(Rng& rng, const ShellRecipe& shell);

// The fraction of `sampling`'s elevations in [lo_deg, hi_deg] that lie at or above `deg`: its
// distribution, for tests and documentation.
double elevation_survival(ElevationSampling sampling, double lo_deg, double hi_deg, double deg);

// A rotation uniform over SO(3) (Haar measure), from three numbers uniform in [0, 1): Shoemake's
// unit quaternion (Graphics Gems III, "Uniform random rotations").
Mat3 rotation_from_unit_cube(double u1, double u2, double u3);
Mat3 draw_rotation(Rng& rng);

}  // namespace ov9d
