// The order samples are written in, so that shards mix scenes without the writer holding the
// dataset in memory. Without a seed: the dataset's order (scenes by split and name, images by
// id). With a seed: the scenes in a seeded permutation, cut into windows of consecutive whole
// scenes holding at least `window_images` images, and each window's images in a seeded
// permutation of their own. A loader's shuffle buffer then sees many objects at once, and the
// writer holds one window's annotations rather than the dataset's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace ov9d {

struct SampleOrderSettings {
    std::optional<std::uint64_t> seed;
    int window_images = 20000;
};

// The scene indices (into `scene_images`, each scene's image count) of each window, in
// writing order. Without a seed each scene is a window of its own.
std::vector<std::vector<size_t>> scene_windows(const std::vector<int>& scene_images,
                                               const SampleOrderSettings& settings);

// A permutation of 0 … n-1 (Fisher–Yates) drawn from (seed, ShardOrder, stream, index), the
// identity without a seed.
std::vector<size_t> seeded_permutation(size_t n, const std::optional<std::uint64_t>& seed,
                                       std::uint64_t stream, std::uint64_t index);

}  // namespace ov9d
