#include "ov9d/symmetry/axis_candidates.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace ov9d {
namespace {

void add_unique(std::vector<Vec3>* axes, const Vec3& axis) {
    for (const Vec3& a : *axes)
        if (same_axis(a, axis, 1e-3)) return;
    axes->push_back(axis.normalized());
}

}  // namespace

bool same_axis(const Vec3& a, const Vec3& b, double angle_rad) {
    return std::abs(a.normalized().dot(b.normalized())) >= std::cos(angle_rad);
}

std::vector<Vec3> hemisphere_directions(int count) {
    std::vector<Vec3> directions;
    directions.reserve(count);
    const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double z = 1.0 - (i + 0.5) / count;  // (0, 1]: the upper hemisphere
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = golden_angle * i;
        directions.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
    return directions;
}

std::vector<Vec3> perpendicular_directions(const Vec3& axis, int count) {
    const Vec3 a = axis.normalized();
    const Vec3 helper = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 u = a.cross(helper).normalized();
    const Vec3 v = a.cross(u);
    std::vector<Vec3> directions;
    directions.reserve(count);
    for (int i = 0; i < count; ++i) {
        const double phi = M_PI * i / count;
        directions.push_back(std::cos(phi) * u + std::sin(phi) * v);
    }
    return directions;
}

AxisCandidates axis_candidates(const SurfaceMoments& moments, double relative_gap,
                               int sphere_directions) {
    AxisCandidates c;
    add_unique(&c.axes, Vec3::UnitX());
    add_unique(&c.axes, Vec3::UnitY());
    add_unique(&c.axes, Vec3::UnitZ());
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(moments.covariance_mm2);
    for (int i = 0; i < 3; ++i) add_unique(&c.axes, eigen.eigenvectors().col(i));
    const Vec3 lambda = eigen.eigenvalues();  // ascending
    const double scale = std::max(lambda[2], 1e-12);
    c.isotropic = (lambda[2] - lambda[0]) <= relative_gap * scale;
    if (c.isotropic) c.sphere = hemisphere_directions(sphere_directions);
    return c;
}

}  // namespace ov9d
