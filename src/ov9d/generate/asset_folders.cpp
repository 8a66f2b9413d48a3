#include "ov9d/generate/asset_folders.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ov9d/core/error.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

bool image_extension(std::string ext) {
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* known : {".png", ".jpg", ".jpeg", ".exr", ".hdr", ".tif", ".tiff", ".bmp"})
        if (ext == known) return true;
    return false;
}

// Overlap of [a0, a1) with the unit pixel [i, i + 1).
double overlap(double a0, double a1, int i) {
    return std::max(0.0, std::min(a1, double(i + 1)) - std::max(a0, double(i)));
}

}  // namespace

std::vector<std::string> list_image_files(const std::string& folder, const std::string& what) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) throw Error(folder, what + " folder does not exist");
    std::vector<std::string> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.empty() || name[0] == '.' || !entry.is_regular_file(ec)) continue;
        if (image_extension(entry.path().extension().string()))
            files.push_back(entry.path().string());
    }
    if (ec) throw Error(folder, "cannot list the " + what + " folder: " + ec.message());
    std::sort(files.begin(), files.end());
    if (files.empty())
        throw Error(folder, "holds no " + what + " (png, jpg, exr, hdr, tif or bmp files)");
    return files;
}

std::shared_ptr<const BackgroundImages::Decoded> BackgroundImages::decoded(int index) const {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = cache_.find(index);
        if (it != cache_.end()) return it->second;
    }
    if (index < 0 || index >= size())
        throw Error("background images", "no image " + std::to_string(index));
    const std::string& path = paths_[size_t(index)];
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path, "cannot read the background image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const int w = spec.width, h = spec.height, c = spec.nchannels;
    if (w <= 0 || h <= 0 || c <= 0 || double(w) * h > 1e8)
        throw Error(path, "background image has no pixels or is unreasonably large");
    std::vector<float> pixels(size_t(w) * h * c);
    if (!in->read_image(0, 0, 0, c, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw Error(path, "cannot decode the background image: " + in->geterror());
    // 8-bit photographs are sRGB-encoded; float formats (EXR, HDR) are linear already.
    const bool srgb = spec.format.basetype == OIIO::TypeDesc::UINT8 ||
                      spec.format.basetype == OIIO::TypeDesc::UINT16;
    auto out = std::make_shared<Decoded>();
    out->width = w;
    out->height = h;
    out->linear.resize(size_t(w) * h);
    for (size_t i = 0; i < out->linear.size(); ++i) {
        const float* p = &pixels[i * size_t(c)];
        Rgb v = c >= 3 ? Rgb(p[0], p[1], p[2]) : Rgb::Constant(p[0]);
        if (srgb)
            for (int k = 0; k < 3; ++k) v[k] = srgb_to_linear(std::clamp(v[k], 0.0f, 1.0f));
        out->linear[i] = v.allFinite() ? Rgb(v.cwiseMax(0.0f)) : Rgb(Rgb::Zero());
    }
    std::lock_guard<std::mutex> lock(mutex_);
    return cache_.emplace(index, std::move(out)).first->second;
}

std::vector<Rgb> BackgroundImages::frame_background(int index, int width, int height,
                                                    const Vec2& crop01) const {
    const std::shared_ptr<const Decoded> src = decoded(index);
    // Cover: scale so the image fills the frame, then crop the excess along one axis.
    const double scale = std::max(double(width) / src->width, double(height) / src->height);
    const double crop_w = width / scale, crop_h = height / scale;  // in source pixels
    const double x0 = (src->width - crop_w) * std::clamp(crop01.x(), 0.0, 1.0);
    const double y0 = (src->height - crop_h) * std::clamp(crop01.y(), 0.0, 1.0);
    std::vector<Rgb> out(size_t(width) * height);
    // Box filter: each frame pixel averages the source area it covers, weighted by overlap.
    for (int y = 0; y < height; ++y) {
        const double sy0 = y0 + y / scale, sy1 = y0 + (y + 1) / scale;
        for (int x = 0; x < width; ++x) {
            const double sx0 = x0 + x / scale, sx1 = x0 + (x + 1) / scale;
            Rgb sum = Rgb::Zero();
            double weight = 0;
            for (int j = std::max(0, int(sy0)); j < std::min(src->height, int(std::ceil(sy1)));
                 ++j) {
                const double wy = overlap(sy0, sy1, j);
                for (int i = std::max(0, int(sx0)); i < std::min(src->width, int(std::ceil(sx1)));
                     ++i) {
                    const double w = wy * overlap(sx0, sx1, i);
                    sum += float(w) * src->linear[size_t(j) * src->width + i];
                    weight += w;
                }
            }
            out[size_t(y) * width + x] = weight > 0 ? Rgb(sum / float(weight)) : Rgb::Zero();
        }
    }
    return out;
}

Environment EnvironmentMaps::environment(int index, double strength, double rotation_rad,
                                         const Vec3& up_world,
                                         const RigidTransform& cam_from_world) const {
    std::shared_ptr<const Environment> map;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = cache_.find(index);
        if (it != cache_.end()) map = it->second;
    }
    if (index < 0 || index >= size())
        throw Error("environment maps", "no map " + std::to_string(index));
    if (!map) {
        auto loaded = std::make_shared<const Environment>(
            load_environment(paths_[size_t(index)], Rgb::Ones(), Mat3::Identity()));
        std::lock_guard<std::mutex> lock(mutex_);
        map = cache_.emplace(index, std::move(loaded)).first->second;
    }
    // env_from_world: turn up onto the map's +y, then spin about it by −rotation, so the world
    // sees the map turned by +rotation about up.
    const Mat3 align =
        Eigen::Quaterniond::FromTwoVectors(up_world, Vec3::UnitY()).toRotationMatrix();
    const Mat3 spin = Eigen::AngleAxisd(-rotation_rad, Vec3::UnitY()).toRotationMatrix();
    Environment env = *map;
    env.set_env_from_cam(spin * align * cam_from_world.R.transpose());
    env.set_strength(float(strength));
    return env;
}

}  // namespace ov9d
