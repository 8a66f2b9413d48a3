// The folders a recipe draws from: background photographs and lat-long environment maps. Files
// are listed once, in byte order of their names (so an index drawn from the seed means the same
// file on every machine), decoded on first use and kept, shared by all threads.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/render/color.h"
#include "ov9d/render/environment.h"

namespace ov9d {

// Files of `folder` (not below it) whose extension OpenImageIO reads as an image, sorted; throws
// ov9d::Error if the folder is missing or holds none. `what` names them in messages.
std::vector<std::string> list_image_files(const std::string& folder, const std::string& what);

class BackgroundImages {
  public:
    explicit BackgroundImages(std::vector<std::string> paths) : paths_(std::move(paths)) {}
    int size() const { return int(paths_.size()); }
    // Image `index` scaled (area filter) to cover width × height, cropped where `crop01` says
    // (0: left/top, 1: right/bottom of the excess), as linear RGB, row 0 at the top.
    // Throws ov9d::Error naming the file if it does not decode.
    std::vector<Rgb> frame_background(int index, int width, int height, const Vec2& crop01) const;

  private:
    struct Decoded {
        int width = 0, height = 0;
        std::vector<Rgb> linear;
    };
    std::shared_ptr<const Decoded> decoded(int index) const;

    std::vector<std::string> paths_;
    mutable std::mutex mutex_;
    mutable std::map<int, std::shared_ptr<const Decoded>> cache_;
};

class EnvironmentMaps {
  public:
    explicit EnvironmentMaps(std::vector<std::string> paths) : paths_(std::move(paths)) {}
    int size() const { return int(paths_.size()); }
    // Map `index` (its y axis along `up_world`, turned by `rotation_rad` about it) seen from a
    // camera, at `strength`. A copy: views render in parallel.
    Environment environment(int index, double strength, double rotation_rad, const Vec3& up_world,
                            const RigidTransform& cam_from_world) const;

  private:
    std::vector<std::string> paths_;
    mutable std::mutex mutex_;
    mutable std::map<int, std::shared_ptr<const Environment>> cache_;
};

}  // namespace ov9d
