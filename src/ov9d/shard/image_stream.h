// The images `ov9d shard` takes, in writing order (sample_order.h), one shuffle window's
// annotations in memory at a time: the producer of the writing pipeline. An image the split
// filter leaves out is skipped; the samples already in finished shards are checked against
// their keys and marked, so a resumed run builds only what is missing.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ov9d/io/dataset.h"
#include "ov9d/shard/image_sample.h"
#include "ov9d/shard/instance_crop.h"
#include "ov9d/shard/sample_order.h"
#include "ov9d/shard/split_filter.h"

namespace ov9d {

// One image on its way through the pipeline.
struct ImageTask {
    std::shared_ptr<const SceneData> scene;
    int im_id = 0;
    size_t already_written = 0;  // its first samples are in finished shards
    std::vector<ShardSample> samples;
};

// The keys the finished shards hold, one shard at a time, checked against this run's order.
class FinishedShards {
  public:
    FinishedShards(std::string folder, int shards) : folder_(std::move(folder)), shards_(shards) {}
    bool exhausted();
    // Consumes the next key; throws ov9d::Error naming the shard unless it is `expected`.
    void consume(const std::string& expected);
    long long samples() const { return samples_; }

  private:
    std::string folder_;
    int shards_, shard_ = 0;
    std::vector<std::string> keys_;
    size_t next_ = 0;
    long long samples_ = 0;
};

// The sample keys of an image (instance crops: those the settings keep, the others counted in
// *skipped by reason when given).
using SampleKeys = std::function<std::vector<std::string>(
    const SceneData& scene, int im_id, std::map<std::string, long long>* skipped)>;

class ImageStream {
  public:
    // `roots`: the dataset, or the work units of one job (scene_data.h).
    ImageStream(std::vector<DatasetLayout> roots, std::vector<SceneDir> scenes,
                const SampleOrderSettings& order, const SplitFilter& filter, SampleKeys keys,
                FinishedShards* finished);

    // The next image the filter keeps, or nullptr at the end. `on_skipped` is called for each
    // image the filter leaves out.
    std::shared_ptr<ImageTask> next(const std::function<void()>& on_skipped);

    long long images() const { return images_; }  // kept so far
    const std::map<std::string, long long>& skipped() const { return skipped_; }

  private:
    void load_window(size_t w);

    std::vector<DatasetLayout> roots_;
    std::vector<SceneDir> scenes_;
    std::vector<std::vector<size_t>> windows_;
    SampleOrderSettings order_;
    const SplitFilter& filter_;
    SampleKeys keys_;
    FinishedShards* finished_;
    size_t window_ = 0, position_ = 0;
    std::vector<std::shared_ptr<const SceneData>> window_scenes_;
    std::vector<std::pair<size_t, int>> window_images_;  // (scene in window, im_id)
    long long images_ = 0;
    std::map<std::string, long long> skipped_;
};

}  // namespace ov9d
