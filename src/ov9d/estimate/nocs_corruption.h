// Corrupting oracle NOCS on purpose, to measure how an estimator copes with a network's errors.
#pragma once

#include <vector>

#include "ov9d/core/rng.h"
#include "ov9d/core/transform.h"

namespace ov9d {

// Adds N(0, sigma²) to every coordinate (NOCS units), then replaces round(fraction · n) points,
// chosen uniformly without replacement, by uniform values in [0, 1]³. Deterministic in `rng`.
void corrupt_nocs(std::vector<Vec3>* nocs01, double sigma, double outlier_fraction, Rng& rng);

}  // namespace ov9d
