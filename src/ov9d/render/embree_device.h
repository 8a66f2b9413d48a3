// The Embree device: one per process is enough; BVHs of every model hang off it.
#pragma once

#include <embree3/rtcore.h>

#include <string>

namespace ov9d {

class EmbreeDevice {
  public:
    EmbreeDevice();
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return device_; }
    // Throws ov9d::Error with Embree's last message if the device recorded an error.
    void check(const std::string& what) const;

  private:
    RTCDevice device_ = nullptr;
};

}  // namespace ov9d
