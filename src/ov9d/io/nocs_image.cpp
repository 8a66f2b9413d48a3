#include "ov9d/io/nocs_image.h"

#include <algorithm>
#include <cmath>

#include "ov9d/core/error.h"
#include "ov9d/io/image_file.h"

namespace ov9d {

namespace {

void check_sizes(const NocsMap& map) {
    const size_t n = size_t(std::max(map.width, 0)) * size_t(std::max(map.height, 0));
    if (map.width <= 0 || map.height <= 0 || map.nocs.size() != n || map.visible.size() != n)
        throw Error("", "NOCS map of " + std::to_string(map.width) + "×" +
                            std::to_string(map.height) + " has " + std::to_string(map.nocs.size()) +
                            " values and " + std::to_string(map.visible.size()) +
                            " visibility flags");
}

// A visible pixel's value as stored; non-finite values (a renderer bug) store as "none" rather
// than poisoning the file.
Eigen::Vector3f stored_nocs(const NocsMap& map, size_t p) {
    const Eigen::Vector3f& v = map.nocs[p];
    if (!map.visible[p] || !v.allFinite()) return Eigen::Vector3f::Zero();
    return v.cwiseMax(0.0f).cwiseMin(1.0f);
}

}  // namespace

NocsPngImage nocs_to_png_values(const NocsMap& map) {
    check_sizes(map);
    NocsPngImage png;
    png.width = map.width;
    png.height = map.height;
    png.channels = 3;
    png.pixels.resize(map.nocs.size() * 3);
    for (size_t p = 0; p < map.nocs.size(); ++p) {
        const Eigen::Vector3f v = stored_nocs(map, p);
        for (int c = 0; c < 3; ++c)
            png.pixels[3 * p + c] = std::uint16_t(std::lround(double(v[c]) * 65535.0));
    }
    return png;
}

NocsMap nocs_from_png_values(const NocsPngImage& png) {
    if (png.channels != 3 || png.pixels.size() != size_t(png.width) * png.height * 3)
        throw Error("", "NOCS PNG values must be width×height×3");
    NocsMap map;
    map.width = png.width;
    map.height = png.height;
    map.nocs.resize(size_t(png.width) * png.height);
    map.visible.resize(map.nocs.size());
    for (size_t p = 0; p < map.nocs.size(); ++p) {
        const std::uint16_t* v = &png.pixels[3 * p];
        map.visible[p] = (v[0] | v[1] | v[2]) != 0;
        for (int c = 0; c < 3; ++c) map.nocs[p][c] = float(v[c] / 65535.0);
    }
    return map;
}

void write_nocs_png(const std::string& path, const NocsMap& map) {
    write_image_file(path, nocs_to_png_values(map), "png", "", "NOCS PNG");
}

NocsPngImage read_nocs_png(const std::string& path) {
    return read_image_file<std::uint16_t>(path, "png", 3, "NOCS PNG");
}

void write_nocs_exr(const std::string& path, const NocsMap& map) {
    check_sizes(map);
    Image<float> exr;
    exr.width = map.width;
    exr.height = map.height;
    exr.channels = 3;
    exr.pixels.resize(map.nocs.size() * 3);
    for (size_t p = 0; p < map.nocs.size(); ++p) {
        const Eigen::Vector3f v = stored_nocs(map, p);
        for (int c = 0; c < 3; ++c) exr.pixels[3 * p + c] = v[c];
    }
    write_image_file(path, exr, "openexr", "zip", "NOCS EXR");
}

NocsMap read_nocs_exr(const std::string& path) {
    const Image<float> exr = read_image_file<float>(path, "openexr", 3, "NOCS EXR");
    NocsMap map;
    map.width = exr.width;
    map.height = exr.height;
    map.nocs.resize(size_t(exr.width) * exr.height);
    map.visible.resize(map.nocs.size());
    for (size_t p = 0; p < map.nocs.size(); ++p) {
        const float* v = &exr.pixels[3 * p];
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(v[c])) throw Error(path, "NOCS EXR holds a non-finite value");
            map.nocs[p][c] = v[c];
        }
        map.visible[p] = v[0] != 0 || v[1] != 0 || v[2] != 0;
    }
    return map;
}

NocsImage nocs_image_from_png(const NocsPngImage& png) {
    NocsImage image;
    image.width = png.width;
    image.height = png.height;
    image.channels = png.channels;
    image.pixels.resize(png.pixels.size());
    for (std::size_t i = 0; i < png.pixels.size(); ++i) image.pixels[i] = png.pixels[i] / 65535.0f;
    return image;
}

}  // namespace ov9d
