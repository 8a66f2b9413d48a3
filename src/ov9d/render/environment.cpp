#include "ov9d/render/environment.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

#include "ov9d/core/error.h"

namespace ov9d {

Environment::Environment(const Rgb& radiance) : constant_(radiance.cwiseMax(0.0f)) {
    black_ = !(constant_.maxCoeff() > 0.0f);
    mean_luminance_ = luminance(constant_);
}

Environment::Environment(std::vector<Rgb> texels, int width, int height, const Rgb& scale,
                         const Mat3& env_from_cam)
    : texels_(std::move(texels)), width_(width), height_(height), env_from_cam_(env_from_cam) {
    if (width <= 0 || height <= 0 || texels_.size() != size_t(width) * height)
        throw Error("environment", "image size does not match its texels");
    std::vector<double> weights(texels_.size());
    double sum = 0.0, solid_angle = 0.0;
    for (int y = 0; y < height; ++y) {
        const double sin_theta = std::sin(M_PI * (y + 0.5) / height);
        for (int x = 0; x < width; ++x) {
            Rgb& t = texels_[size_t(y) * width + x];
            t = t.cwiseProduct(scale);
            if (!t.allFinite()) t = Rgb::Zero();
            t = t.cwiseMax(0.0f);
            const double lum = luminance(t);
            weights[size_t(y) * width + x] = lum * sin_theta;
            sum += lum * sin_theta;
            solid_angle += sin_theta;
        }
    }
    black_ = map_black_ = !(sum > 0);
    mean_luminance_ = map_mean_luminance_ = solid_angle > 0 ? sum / solid_angle : 0.0;
    if (!black_) distribution_ = Distribution2D(weights, width, height);
}

Vec2 Environment::to_uv(const Vec3& d) const {
    const double u = 0.5 + std::atan2(d.x(), -d.z()) / (2.0 * M_PI);
    const double v = std::acos(std::clamp(d.y(), -1.0, 1.0)) / M_PI;
    return {u - std::floor(u), std::clamp(v, 0.0, 1.0)};
}

Vec3 Environment::from_uv(const Vec2& uv) const {
    const double phi = (uv.x() - 0.5) * 2.0 * M_PI, theta = uv.y() * M_PI;
    const double s = std::sin(theta);
    return {s * std::sin(phi), std::cos(theta), -s * std::cos(phi)};
}

Rgb Environment::radiance(const Vec3& dir_cam) const {
    if (texels_.empty()) return constant_;
    const Vec2 uv = to_uv((env_from_cam_ * dir_cam).normalized());
    const int x = std::clamp(int(uv.x() * width_), 0, width_ - 1);
    const int y = std::clamp(int(uv.y() * height_), 0, height_ - 1);
    return strength_ * texels_[size_t(y) * width_ + x];
}

void Environment::set_strength(float strength) {
    if (texels_.empty()) return;
    strength_ = strength > 0 ? strength : 0.0f;
    black_ = map_black_ || strength_ == 0;
    mean_luminance_ = map_mean_luminance_ * strength_;
}

bool Environment::sample(const Vec2& u, Vec3* dir_cam, Rgb* radiance_out, double* pdf) const {
    if (black_) return false;
    if (texels_.empty()) {
        // Uniform over the sphere.
        const double z = 1.0 - 2.0 * u.x(), r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = 2.0 * M_PI * u.y();
        *dir_cam = Vec3(r * std::cos(phi), r * std::sin(phi), z);
        *radiance_out = constant_;
        *pdf = 1.0 / (4.0 * M_PI);
        return true;
    }
    double pdf_uv;
    const Vec2 uv = distribution_.sample(u, &pdf_uv);
    const double sin_theta = std::sin(uv.y() * M_PI);
    if (!(pdf_uv > 0) || !(sin_theta > 0)) return false;
    *dir_cam = env_from_cam_.transpose() * from_uv(uv);
    *radiance_out = radiance(*dir_cam);
    *pdf = pdf_uv / (2.0 * M_PI * M_PI * sin_theta);
    return true;
}

double Environment::pdf(const Vec3& dir_cam) const {
    if (black_) return 0.0;
    if (texels_.empty()) return 1.0 / (4.0 * M_PI);
    const Vec2 uv = to_uv((env_from_cam_ * dir_cam).normalized());
    const double sin_theta = std::sin(uv.y() * M_PI);
    if (!(sin_theta > 0)) return 0.0;
    return distribution_.pdf(uv) / (2.0 * M_PI * M_PI * sin_theta);
}

Environment load_environment(const std::string& path, const Rgb& scale, const Mat3& env_from_cam) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path, "cannot read environment map: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const int w = spec.width, h = spec.height, c = spec.nchannels;
    if (w <= 0 || h <= 0 || c <= 0) throw Error(path, "environment map has no pixels");
    std::vector<float> pixels(size_t(w) * h * c);
    if (!in->read_image(0, 0, 0, c, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw Error(path, "cannot decode environment map: " + in->geterror());
    std::vector<Rgb> texels(size_t(w) * h);
    for (size_t i = 0; i < texels.size(); ++i) {
        const float* p = &pixels[i * c];
        texels[i] = c >= 3 ? Rgb(p[0], p[1], p[2]) : Rgb::Constant(p[0]);
    }
    return Environment(std::move(texels), w, h, scale, env_from_cam);
}

}  // namespace ov9d
