// Where shadow rays leave a smooth-shaded triangle. A coarse scan shaded with vertex normals
// shadows itself along the terminator: the flat facets around a point occlude light that its
// interpolated normal faces, which draws a dark, faceted band where the shading says light. The
// shadow ray therefore starts on the curved surface the vertex normals describe instead: each
// vertex's tangent plane, blended by the barycentrics (J. Hanika, "Hacking the Shadow
// Terminator", Ray Tracing Gems II, 2021). Cycles does the same (its object setting "shadow
// terminator geometry offset", on by default), so renders compare with BlenderProc's there.
#pragma once

#include "ov9d/core/transform.h"

namespace ov9d {

// `p` lies on the triangle with `corners` and barycentrics `b` (b[i] weighs corners[i]);
// `corner_normals` are the triangle's vertex normals, `ng_front` its geometric normal turned to
// the side the ray came from. The point moves only outwards, onto the tangent planes it lies
// below (convex parts): where the surface is flat or concave it stays where it is.
Vec3 shadow_origin_on_smooth_surface(const Vec3& p, const Vec3 corners[3],
                                     const Vec3 corner_normals[3], const double b[3],
                                     const Vec3& ng_front);

// Where a shadow ray along unit `dir` starts, from the lifted origin `p_lifted` of the point `p` on
// a facet of geometric normal `ng`: at p_lifted, unless the ray heads back through the facet's
// plane (light below the facet that the shading normal faces): then where it crosses that plane,
// so the facet does not shadow what its smooth surface faces (Cycles skips a shadow ray's own
// triangle likewise).
Vec3 shadow_ray_start(const Vec3& p, const Vec3& p_lifted, const Vec3& ng, const Vec3& dir);

}  // namespace ov9d
