#include "ov9d/render/shadow_terminator.h"

#include <algorithm>

namespace ov9d {

Vec3 shadow_origin_on_smooth_surface(const Vec3& p, const Vec3 corners[3],
                                     const Vec3 corner_normals[3], const double b[3],
                                     const Vec3& ng_front) {
    // The barycentric blend of p's projections onto the vertices' tangent planes (Phong
    // tessellation's surface), taken half-way: on a sphere the full projections overshoot by as
    // much as the facet lies inside (each tangent plane lies outside the sphere), and half of
    // them is the sphere to second order in the facet's size.
    Vec3 lift = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
        // Normals as the shading sees them: on the side the ray came from.
        const Vec3 n =
            corner_normals[i].dot(ng_front) < 0 ? Vec3(-corner_normals[i]) : corner_normals[i];
        // Up to vertex i's tangent plane, if p lies below it.
        const double below = std::min(0.0, (p - corners[i]).dot(n));
        lift -= b[i] * below * n;
    }
    return p + 0.5 * lift;
}

Vec3 shadow_ray_start(const Vec3& p, const Vec3& p_lifted, const Vec3& ng, const Vec3& dir) {
    const double height = (p_lifted - p).dot(ng), towards = dir.dot(ng);
    return height * towards < 0 ? Vec3(p_lifted - (height / towards) * dir) : p_lifted;
}

}  // namespace ov9d
