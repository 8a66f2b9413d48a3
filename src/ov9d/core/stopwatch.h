// Wall-clock timing of stages, for the timings and progress lines long runs print.
#pragma once

#include <chrono>

namespace ov9d {

using SteadyClock = std::chrono::steady_clock;

inline double seconds_since(SteadyClock::time_point start) {
    return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace ov9d
