#include "ov9d/scene/sampling.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace ov9d {

namespace {

constexpr double kDegree = M_PI / 180.0;

double cot_squared(double deg) {
    const double t = std::tan(deg * kDegree);
    return 1.0 / (t * t);
}

// Draws with one number uniform in [0, 1) whatever the sampling, so every mode consumes the
// stream alike.
double elevation_deg_from(ElevationSampling sampling, const Range& el, double u) {
    if (el.lo == el.hi) return el.lo;
    switch (sampling) {
        case ElevationSampling::BlenderProc: {
            // A point uniform on the annulus of radii cot(hi) … cot(lo) in the plane z = 1:
            // its squared radius is uniform, its elevation atan(1 / radius).
            const double r2_lo = el.hi >= 90 ? 0.0 : cot_squared(el.hi);
            const double r2 = r2_lo + u * (cot_squared(el.lo) - r2_lo);
            return std::atan2(1.0, std::sqrt(r2)) / kDegree;
        }
        case ElevationSampling::Area: {
            const double s_lo = std::sin(el.lo * kDegree), s_hi = std::sin(el.hi * kDegree);
            return std::asin(std::clamp(s_lo + u * (s_hi - s_lo), -1.0, 1.0)) / kDegree;
        }
        case ElevationSampling::Uniform:
            return el.lo + u * (el.hi - el.lo);
    }
    return el.lo;
}

}  // namespace

double draw(Rng& rng, const Range& r) {
    return r.lo == r.hi ? r.lo : rng.uniform(r.lo, r.hi);
}

Vec3 draw(Rng& rng, const ColorRange& c) {
    Vec3 out;
    for (int i = 0; i < 3; ++i)
        out[i] = c.lo[size_t(i)] == c.hi[size_t(i)] ? c.lo[size_t(i)]
                                                    : rng.uniform(c.lo[size_t(i)], c.hi[size_t(i)]);
    return out;
}

int draw_integer(Rng& rng, const Range& r) {
    const int lo = int(r.lo), hi = int(r.hi);
    return lo + int(rng.below(std::uint32_t(hi - lo + 1)));
}

ShellPoint draw_shell_point(Rng& rng, const ShellRecipe& shell) {
    ShellPoint p;
    p.azimuth_deg = rng.uniform(0, 360);
    const double u = shell.elevation_deg.lo == shell.elevation_deg.hi ? 0.0 : rng.uniform();
    p.elevation_deg = elevation_deg_from(shell.sampling, shell.elevation_deg, u);
    p.radius_mm = draw(rng, shell.radius_mm);
    const double az = p.azimuth_deg * kDegree, el = p.elevation_deg * kDegree;
    p.direction = Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    return p;
}

double elevation_survival(ElevationSampling sampling, double lo_deg, double hi_deg, double deg) {
    if (deg <= lo_deg) return 1.0;
    if (deg > hi_deg) return 0.0;
    switch (sampling) {
        case ElevationSampling::BlenderProc: {
            const double r2_lo = hi_deg >= 90 ? 0.0 : cot_squared(hi_deg);
            const double r2 = deg >= 90 ? 0.0 : cot_squared(deg);
            return (r2 - r2_lo) / (cot_squared(lo_deg) - r2_lo);
        }
        case ElevationSampling::Area: {
            const double s_hi = std::sin(hi_deg * kDegree);
            return (s_hi - std::sin(deg * kDegree)) / (s_hi - std::sin(lo_deg * kDegree));
        }
        case ElevationSampling::Uniform:
            return (hi_deg - deg) / (hi_deg - lo_deg);
    }
    return 0.0;
}

Mat3 rotation_from_unit_cube(double u1, double u2, double u3) {
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    const double t2 = 2.0 * M_PI * u2, t3 = 2.0 * M_PI * u3;
    // (w, x, y, z) uniform on the unit 3-sphere.
    const Eigen::Quaterniond q(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2),
                               b * std::sin(t3));
    return q.toRotationMatrix();
}

Mat3 draw_rotation(Rng& rng) {
    const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
    return rotation_from_unit_cube(u1, u2, u3);
}

}  // namespace ov9d
