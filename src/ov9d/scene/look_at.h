// Cameras placed by where they stand and what they look at: the viewpoints of single-object
// renders (a camera on a sphere around the object, looking at its centre).
#pragma once

#include "ov9d/core/transform.h"

namespace ov9d {

// An OpenCV camera (x right, y down, z forward) at `eye_world` looking at `target_world`, rolled
// so that `up_world` points up in the image (towards smaller v). When `up_world` is (nearly)
// parallel to the view direction, the world axis least aligned with the view is used as up
// instead, so straight-down and straight-up views are still defined and repeatable.
// Throws ov9d::Error on non-finite input, eye == target, or a zero up vector.
RigidTransform cam_from_world_look_at(const Vec3& eye_world, const Vec3& target_world,
                                      const Vec3& up_world);

// The unit direction at azimuth `az_deg` and elevation `el_deg` about the axis `up` (any length,
// non-zero): elevation is the angle above the plane orthogonal to up; azimuth turns
// counter-clockwise seen from up's tip, starting from the reference direction, which is the
// world axis least aligned with up (first of x, y, z on a tie) made orthogonal to it. For up = +y
// (OmniObject3D's model frame) azimuth 0 is +x (the front) and azimuth 90 is −z.
Vec3 direction_from_azimuth_elevation(double az_deg, double el_deg, const Vec3& up);

}  // namespace ov9d
