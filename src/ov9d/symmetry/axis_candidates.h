// Where symmetry axes can be: a rotation that leaves the surface unchanged commutes with its
// covariance, so with three distinct eigenvalues every axis is an eigenvector (and 2-fold);
// with two equal ones the odd eigenvector may be an axis of any order and the others lie in its
// perpendicular plane; with three equal ones (cubes, spheres, some prisms) any direction may be,
// and the sphere of directions is searched.
#pragma once

#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/symmetry/surface_samples.h"

namespace ov9d {

struct AxisCandidates {
    std::vector<Vec3> axes;    // the model axes and the principal axes, unit, deduplicated
    std::vector<Vec3> sphere;  // directions over a hemisphere when the covariance is isotropic
    bool isotropic = false;
};

// Eigenvalues within `relative_gap` of each other count as equal (noise and scanning make exact
// equality rare).
AxisCandidates axis_candidates(const SurfaceMoments& moments, double relative_gap = 0.05,
                               int sphere_directions = 1200);

// `count` unit directions spread evenly over the hemisphere z ≥ 0 (a Fibonacci lattice):
// an axis and its opposite are the same axis.
std::vector<Vec3> hemisphere_directions(int count);

// `count` unit directions perpendicular to `axis`, over half a turn.
std::vector<Vec3> perpendicular_directions(const Vec3& axis, int count);

// Whether `a` and `b` are the same axis (either sign) within `angle_rad`.
bool same_axis(const Vec3& a, const Vec3& b, double angle_rad);

}  // namespace ov9d
