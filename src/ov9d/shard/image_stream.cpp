#include "ov9d/shard/image_stream.h"

#include <filesystem>

#include <tbb/parallel_for.h>

#include "ov9d/core/error.h"
#include "ov9d/shard/shard_folder.h"
#include "ov9d/shard/shard_sample.h"

namespace ov9d {

bool FinishedShards::exhausted() {
    while (next_ >= keys_.size() && shard_ < shards_) {
        keys_ = shard_sample_keys(
            (std::filesystem::path(folder_) / shard_file_name(shard_++)).string());
        next_ = 0;
    }
    return next_ >= keys_.size();
}

void FinishedShards::consume(const std::string& expected) {
    if (keys_[next_] != expected)
        throw Error((std::filesystem::path(folder_) / shard_file_name(shard_ - 1)).string(),
                    "holds sample " + keys_[next_] + " where this run's order has " + expected +
                        ": the dataset or the settings changed since it was written; remove "
                        "the folder or use another --out");
    ++next_;
    ++samples_;
}

ImageStream::ImageStream(std::vector<DatasetLayout> roots, std::vector<SceneDir> scenes,
                         const SampleOrderSettings& order, const SplitFilter& filter,
                         SampleKeys keys, FinishedShards* finished)
    : roots_(std::move(roots)),
      scenes_(std::move(scenes)),
      order_(order),
      filter_(filter),
      keys_(std::move(keys)),
      finished_(finished) {
    std::vector<int> counts;
    for (const SceneDir& scene : scenes_) counts.push_back(scene.images);
    windows_ = scene_windows(counts, order_);
}

void ImageStream::load_window(size_t w) {
    window_scenes_.assign(windows_[w].size(), nullptr);
    tbb::parallel_for(size_t(0), windows_[w].size(), [&](size_t i) {
        const SceneDir& dir = scenes_[windows_[w][i]];
        window_scenes_[i] =
            std::make_shared<const SceneData>(read_scene_data(roots_, dir.split, dir.name));
    });
    std::vector<std::pair<size_t, int>> images;
    for (size_t i = 0; i < window_scenes_.size(); ++i)
        for (int im_id : window_scenes_[i]->im_ids) images.push_back({i, im_id});
    window_images_.clear();
    for (size_t k : seeded_permutation(images.size(), order_.seed, 1, w))
        window_images_.push_back(images[k]);
    position_ = 0;
}

std::shared_ptr<ImageTask> ImageStream::next(const std::function<void()>& on_skipped) {
    for (;;) {
        while (position_ >= window_images_.size()) {
            if (window_ >= windows_.size()) return nullptr;
            load_window(window_++);
        }
        const auto [i, im_id] = window_images_[position_++];
        if (!filter_.keeps(*window_scenes_[i], im_id)) {
            if (on_skipped) on_skipped();
            continue;
        }
        auto task = std::make_shared<ImageTask>();
        task->scene = window_scenes_[i];
        task->im_id = im_id;
        ++images_;
        for (const std::string& key : keys_(*task->scene, im_id, &skipped_)) {
            if (finished_->exhausted()) break;
            finished_->consume(key);
            ++task->already_written;
        }
        return task;
    }
}

}  // namespace ov9d
