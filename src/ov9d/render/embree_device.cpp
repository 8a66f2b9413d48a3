#include "ov9d/render/embree_device.h"

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

const char* error_name(RTCError e) {
    switch (e) {
        case RTC_ERROR_NONE:
            return "no error";
        case RTC_ERROR_INVALID_ARGUMENT:
            return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION:
            return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY:
            return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU:
            return "unsupported CPU";
        case RTC_ERROR_CANCELLED:
            return "cancelled";
        default:
            return "unknown error";
    }
}

}  // namespace

EmbreeDevice::EmbreeDevice() {
    // Threads come from oneTBB's arena (Debian's Embree uses TBB), shared with our own loops.
    device_ = rtcNewDevice("verbose=0");
    if (!device_)
        throw Error("embree",
                    std::string("cannot create device: ") + error_name(rtcGetDeviceError(nullptr)));
}

EmbreeDevice::~EmbreeDevice() {
    if (device_) rtcReleaseDevice(device_);
}

void EmbreeDevice::check(const std::string& what) const {
    RTCError e = rtcGetDeviceError(device_);
    if (e != RTC_ERROR_NONE) throw Error("embree", what + ": " + error_name(e));
}

}  // namespace ov9d
