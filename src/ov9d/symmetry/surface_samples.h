// Points on a model's surface, drawn by area, each with the colour the surface shows there: the
// raw material of the symmetry scores (a rotation that maps the surface onto itself maps these
// points near other points of the same colour).
#pragma once

#include <cstdint>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"

namespace ov9d {

struct SurfaceSamples {
    std::vector<Eigen::Vector3f> points_mm;  // model frame
    std::vector<Eigen::Vector3f> colors01;   // base colour as shown: sRGB in [0, 1]
};

// `count` points drawn by area from the mesh's triangles (uniform on each), from the stream
// `key`; colours from the base-colour texture (nearest texel) times the material's factor.
SurfaceSamples sample_surface(const Mesh& mesh, int count, std::uint64_t key);

// The surface's exact area moments, from the triangles (no sampling): a rotation that leaves
// the surface unchanged keeps its centroid and commutes with its covariance, so the centroid is
// on every symmetry axis and each symmetry axis is an eigenvector of the covariance.
struct SurfaceMoments {
    double area_mm2 = 0;
    Vec3 centroid_mm = Vec3::Zero();
    Mat3 covariance_mm2 = Mat3::Zero();  // about the centroid, per unit area
};
SurfaceMoments surface_moments(const Mesh& mesh);

}  // namespace ov9d
