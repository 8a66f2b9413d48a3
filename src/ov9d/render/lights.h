// The lights of a frame, for next-event estimation: rectangle lights, point lights, emissive
// triangles of the instances, and the environment. One light is chosen per shading point with
// probability ∝ its estimated power; the returned densities include that choice.
#pragma once

#include <vector>

#include "ov9d/render/distribution.h"
#include "ov9d/render/environment.h"
#include "ov9d/render/frame_scene.h"

namespace ov9d {

// An isotropic point light (camera frame, mm); `intensity` is radiance-equivalent at 1 mm:
// the surface sees intensity / d².
struct PointLight {
    Vec3 position = Vec3::Zero();
    Rgb intensity{1, 1, 1};
};

struct LightSample {
    Vec3 wi;              // unit, from the shading point towards the light
    double distance = 0;  // to the light's surface; infinity for the environment
    Rgb radiance;         // arriving radiance (point lights: intensity / d²)
    double pdf = 0;       // solid angle, including the choice of light; 1 for delta lights
    bool delta = false;
};

class LightSet {
  public:
    LightSet(const FrameScene& scene, std::vector<PointLight> points, const Environment& env);

    bool empty() const { return choice_.total() <= 0; }
    bool sample(const Vec3& p, double u_choice, const Vec2& u, LightSample* s) const;

    // Densities of the same strategy for a direction found by BSDF sampling.
    double pdf_rect(int rect, const Vec3& p, const Vec3& wi, double distance) const;
    double pdf_environment(const Vec3& wi) const;
    double pdf_emissive(int instance, int prim, const Vec3& p, const Vec3& wi, double distance,
                        const Vec3& n_light) const;
    // Radiance a rectangle light sends along −wi from its side (0 from the back if one-sided).
    Rgb rect_radiance(int rect, const Vec3& wi) const;

  private:
    enum class Kind { Rect, Point, Environment, Emissive };
    struct Entry {
        Kind kind;
        int index;  // rect or point index; emissive: first triangle in emissive_
    };
    struct EmissiveTriangle {
        int instance, prim;
        Vec3 p0, e1, e2;  // camera frame
        Rgb emission;
        double area;
    };

    const FrameScene& scene_;
    std::vector<PointLight> points_;
    const Environment& env_;
    std::vector<Entry> entries_;
    Distribution1D choice_;
    std::vector<double> rect_pick_, emissive_pick_;  // pick probability per rect / per triangle
    std::vector<EmissiveTriangle> emissive_;
    Distribution1D emissive_choice_;  // among emissive triangles, by power
    int env_entry_ = -1;
    int emissive_entry_ = -1;
    std::vector<std::vector<int>> emissive_index_;  // instance → prim → emissive_ index (or −1)
};

}  // namespace ov9d
