#include "ov9d/core/rng.h"

#include <cmath>

namespace ov9d {

double Rng::normal() {
    double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace ov9d
