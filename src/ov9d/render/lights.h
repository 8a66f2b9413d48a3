// The lights of a frame, for next-event estimation: rectangle lights, point lights, emissive
// triangles of the instances (one light together), and the environment. One light is chosen per
// shading point, with probability ∝ an estimate of the irradiance it sends there (radiance ×
// solid angle × a bound on the cosine to the shading normal over the light; no occlusion; a
// constant environment, which BSDF sampling finds as well, counts a quarter), mixed with a
// uniform share so that no light the estimate underrates is starved; a one-sided rectangle
// behind the point, which sends it nothing, is never chosen. The returned densities include
// that choice.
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

// Where light is gathered: the shading point and the shading normal on the viewer's side (unit;
// zero: no side preferred), camera frame. Sampling and the densities for MIS must be given the
// same receiver.
struct Receiver {
    Vec3 p = Vec3::Zero();
    Vec3 n = Vec3::Zero();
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

    bool empty() const { return entries_.empty(); }
    // Whether an environment gives light: light sampling alone finds a sky worse than sampling
    // a Lambert surface's cosine does.
    bool has_environment() const { return env_entry_ >= 0; }
    // Whether every surface that emits is among the lights; an emissive sphere (test scenes) is
    // not, and only BSDF sampling finds it.
    bool samples_every_emitter() const { return !unsampled_emitters_; }
    bool sample(const Receiver& at, double u_choice, const Vec2& u, LightSample* s) const;

    // Densities of the same strategy for a direction found by BSDF sampling.
    double pdf_rect(int rect, const Receiver& at, const Vec3& wi, double distance) const;
    double pdf_environment(const Receiver& at, const Vec3& wi) const;
    double pdf_emissive(int instance, int prim, const Receiver& at, const Vec3& wi, double distance,
                        const Vec3& n_light) const;
    // Radiance a rectangle light sends along −wi from its side (0 from the back if one-sided).
    Rgb rect_radiance(int rect, const Vec3& wi) const;

  private:
    enum class Kind { Rect, Point, Environment, Emissive };
    // A light that can give light (zero-radiance lights have none), with what the choice's
    // estimate needs precomputed.
    struct Entry {
        Kind kind;
        int index = 0;               // rect or point index
        Vec3 centre = Vec3::Zero();  // rect: centre; point: position; emissive: power-weighted
        Vec3 normal = Vec3::Zero();  // rect: the side it emits towards
        double size = 0;             // rect: area; emissive: squared radius about the centre
        double radius = 0;           // rect: half its diagonal
        double luminance = 0;        // rect: radiance's; point: intensity's; environment: mean
                                     // radiance's; emissive: Σ radiance's luminance × area
        bool two_sided = false;
    };
    // Roughly the irradiance the entry sends to the receiver; `reachable` false exactly when
    // it sends nothing whatever the surface (the back of a one-sided rectangle).
    double estimate(const Entry& e, const Receiver& at, bool* reachable) const;
    // The choice at a receiver: the estimates' sum and how many entries can reach it.
    struct ChoiceTotals {
        double sum = 0;
        int reachable = 0;
    };
    ChoiceTotals totals(const Receiver& at) const;
    double choice_pmf(const Entry& e, const Receiver& at, const ChoiceTotals& t) const;
    double choice_pmf(int entry, const Receiver& at) const;
    static double choice_pmf(double estimate, bool reachable, const ChoiceTotals& t);
    struct EmissiveTriangle {
        int instance, prim;
        Vec3 p0, e1, e2;   // camera frame
        Vec3 unit_normal;  // e1 × e2, normalised once: every light sample on it needs it
        Rgb emission;
        double area;
    };

    const FrameScene& scene_;
    std::vector<PointLight> points_;
    const Environment& env_;
    std::vector<Entry> entries_;
    std::vector<int> rect_entry_;  // rect → its entry, or −1
    std::vector<EmissiveTriangle> emissive_;
    void add_emissive_triangles(const FrameScene& scene);
    Distribution1D emissive_choice_;  // among emissive triangles, by power
    int env_entry_ = -1;
    int emissive_entry_ = -1;
    bool unsampled_emitters_ = false;
    std::vector<std::vector<int>> emissive_index_;  // instance → prim → emissive_ index (or −1)
};

}  // namespace ov9d
