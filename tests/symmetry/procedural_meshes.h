// Meshes whose symmetries are known exactly, made in the tests: regular prisms and pyramids,
// cones, cylinders, boxes, cubes and spheres, in mm, finely tessellated so that noise added to
// their vertices roughens the surface rather than moving a few corners.
#pragma once

#include <cstdint>

#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"

namespace ov9d::symmetry_test {

// A regular n-gon prism along z: circumradius `radius_mm`, height `height_mm`.
Mesh prism(int n, double radius_mm, double height_mm);
// A regular n-gon pyramid along z (apex up).
Mesh pyramid(int n, double radius_mm, double height_mm);
// A box with the given extents along x, y, z.
Mesh box(const Vec3& size_mm);
// A geodesic sphere (an icosahedron subdivided `level` times, pushed onto the sphere).
Mesh sphere(double radius_mm, int level = 4);

// Every triangle split into k² (edge points shared, so the surface stays closed).
Mesh subdivided(const Mesh& mesh, int k);
// The mesh rotated by R about the origin.
Mesh rotated(const Mesh& mesh, const Mat3& R);
// Every vertex moved by a Gaussian vector whose RMS length is `rms_fraction` of `diameter_mm`.
Mesh noisy(const Mesh& mesh, double rms_fraction, double diameter_mm, std::uint64_t key);
// A uniformly random rotation from the stream `key`.
Mat3 random_rotation(std::uint64_t key);

}  // namespace ov9d::symmetry_test
