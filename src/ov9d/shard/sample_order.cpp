#include "ov9d/shard/sample_order.h"

#include <numeric>
#include <utility>

#include "ov9d/core/rng.h"

namespace ov9d {

std::vector<size_t> seeded_permutation(size_t n, const std::optional<std::uint64_t>& seed,
                                       std::uint64_t stream, std::uint64_t index) {
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t(0));
    if (!seed || n < 2) return order;
    Rng rng(*seed, RngPurpose::ShardOrder, stream, index);
    for (size_t i = n - 1; i > 0; --i) {
        // below() takes 32 bits: a window or a scene list never nears 2^32 entries.
        const size_t j = rng.below(std::uint32_t(i + 1));
        std::swap(order[i], order[j]);
    }
    return order;
}

std::vector<std::vector<size_t>> scene_windows(const std::vector<int>& scene_images,
                                               const SampleOrderSettings& settings) {
    std::vector<std::vector<size_t>> windows;
    if (!settings.seed) {
        for (size_t s = 0; s < scene_images.size(); ++s) windows.push_back({s});
        return windows;
    }
    std::vector<size_t> window;
    long long images = 0;
    for (size_t s : seeded_permutation(scene_images.size(), settings.seed, 0, 0)) {
        window.push_back(s);
        images += scene_images[s];
        if (images >= settings.window_images) {
            windows.push_back(std::move(window));
            window.clear();
            images = 0;
        }
    }
    if (!window.empty()) windows.push_back(std::move(window));
    return windows;
}

}  // namespace ov9d
