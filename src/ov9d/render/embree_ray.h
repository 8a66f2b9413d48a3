// Filling Embree's ray structs: one ray, or one lane of a ray packet, with tnear 0, no motion
// blur, the given mask, and the hit marked empty. Inline, so that the benchmark's bare-Embree
// loops can share them without a call per ray.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Core>

namespace ov9d {

inline void set_ray(RTCRay& ray, const Eigen::Vector3f& org, const Eigen::Vector3f& dir, float tfar,
                    unsigned mask) {
    ray.org_x = org.x();
    ray.org_y = org.y();
    ray.org_z = org.z();
    ray.dir_x = dir.x();
    ray.dir_y = dir.y();
    ray.dir_z = dir.z();
    ray.tnear = 0.0f;
    ray.tfar = tfar;
    ray.time = 0.0f;
    ray.mask = mask;
    ray.id = 0;
    ray.flags = 0;
}

// A closest-hit query: the ray, and a hit that says "nothing yet".
inline RTCRayHit ray_hit_query(const Eigen::Vector3f& org, const Eigen::Vector3f& dir, float tfar,
                               unsigned mask) {
    RTCRayHit rh;
    set_ray(rh.ray, org, dir, tfar, mask);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

// Lane `i` of a closest-hit packet (RTCRayHit4, 8 or 16); the ray's id is its lane.
template <class RayHitN>
inline void set_ray_lane(RayHitN& rh, int i, const Eigen::Vector3f& org, const Eigen::Vector3f& dir,
                         float tfar, unsigned mask) {
    rh.ray.org_x[i] = org.x();
    rh.ray.org_y[i] = org.y();
    rh.ray.org_z[i] = org.z();
    rh.ray.dir_x[i] = dir.x();
    rh.ray.dir_y[i] = dir.y();
    rh.ray.dir_z[i] = dir.z();
    rh.ray.tnear[i] = 0.0f;
    rh.ray.tfar[i] = tfar;
    rh.ray.time[i] = 0.0f;
    rh.ray.mask[i] = mask;
    rh.ray.id[i] = unsigned(i);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace ov9d
