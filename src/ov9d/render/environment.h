// Light from infinitely far away: a constant colour, or a latitude-longitude (equirectangular)
// HDR image, importance sampled by luminance × sin θ. The map's frame has y up; a direction
// d maps to u = 0.5 + atan2(d.x, −d.z) / 2π, v = acos(d.y) / π (row 0 is the zenith).
#pragma once

#include <string>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/render/color.h"
#include "ov9d/render/distribution.h"

namespace ov9d {

class Environment {
  public:
    // Constant radiance in every direction.
    explicit Environment(const Rgb& radiance = Rgb::Zero());
    // A lat-long image (linear RGB, row-major, row 0 at the zenith) times `scale`;
    // `env_from_cam` turns camera-frame directions into the map's frame.
    Environment(std::vector<Rgb> texels, int width, int height, const Rgb& scale,
                const Mat3& env_from_cam);

    Rgb radiance(const Vec3& dir_cam) const;
    // A direction towards the environment with probability ∝ its radiance; false if black.
    bool sample(const Vec2& u, Vec3* dir_cam, Rgb* radiance_out, double* pdf) const;
    double pdf(const Vec3& dir_cam) const;  // solid-angle density of sample()
    bool is_black() const { return black_; }
    // The same radiance in every direction (no image).
    bool is_constant() const { return texels_.empty(); }
    // Mean radiance over the sphere (luminance), for choosing between lights.
    double mean_luminance() const { return mean_luminance_; }
    void set_env_from_cam(const Mat3& env_from_cam) { env_from_cam_ = env_from_cam; }
    // Scales a map's radiance (not a constant one's) without rebuilding its distribution, so one
    // loaded map serves views of different strengths.
    void set_strength(float strength);

  private:
    Vec2 to_uv(const Vec3& d_env) const;
    Vec3 from_uv(const Vec2& uv) const;

    Rgb constant_ = Rgb::Zero();
    std::vector<Rgb> texels_;
    int width_ = 0, height_ = 0;
    Mat3 env_from_cam_ = Mat3::Identity();
    Distribution2D distribution_;
    bool black_ = true;
    double mean_luminance_ = 0.0;
    float strength_ = 1.0f;
    bool map_black_ = true;  // at strength 1
    double map_mean_luminance_ = 0.0;
};

// Reads an HDR/EXR (or any OpenImageIO format) lat-long map; throws ov9d::Error naming the file.
Environment load_environment(const std::string& path, const Rgb& scale, const Mat3& env_from_cam);

}  // namespace ov9d
