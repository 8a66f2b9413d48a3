#include "ov9d/shard/shard_dataset.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/folder_lock.h"
#include "ov9d/shard/image_sample.h"
#include "ov9d/shard/instance_sample.h"
#include "ov9d/shard/sample_key.h"
#include "ov9d/shard/shard_folder.h"
#include "ov9d/shard/shard_manifest.h"
#include "ov9d/shard/shard_sample.h"
#include "ov9d/shard/split_filter.h"
#include "ov9d/shard/tar_shard_writer.h"

namespace fs = std::filesystem;

namespace ov9d {

const char* sample_kind_name(SampleKind kind) {
    return kind == SampleKind::Image ? "image" : "instance";
}

SampleKind parse_sample_kind(const std::string& name) {
    if (name == "image") return SampleKind::Image;
    if (name == "instance") return SampleKind::Instance;
    throw Error("", "--samples must be image or instance, not \"" + name + "\"");
}

namespace {

// The scenes to shard: the split folder asked for (when no splits.json chooses), each scene's
// name fit for keys and unique, since keys carry the scene name only.
std::vector<SceneDir> selected_scenes(const ShardSettings& s) {
    const DatasetSummary summary = scan_dataset(s.dataset);
    std::vector<SceneDir> scenes;
    std::set<std::string> folders;
    for (const SceneDir& scene : summary.scenes) {
        folders.insert(scene.split);
        if (s.splits.empty() && !s.split.empty() && scene.split != s.split) continue;
        scenes.push_back(scene);
    }
    if (scenes.empty()) {
        std::string names;
        for (const std::string& f : folders) names += (names.empty() ? "" : ", ") + f;
        throw Error(s.dataset, "no split folder \"" + s.split + "\"; it has: " + names);
    }
    std::map<std::string, std::string> folder_of;
    for (const SceneDir& scene : scenes) {
        check_scene_name_for_keys(scene.name);
        const auto [it, fresh] = folder_of.emplace(scene.name, scene.split);
        if (!fresh)
            throw Error(s.dataset, "scene " + scene.name + " is in split folders \"" + it->second +
                                       "\" and \"" + scene.split +
                                       "\": sample keys name the scene only; shard one folder "
                                       "at a time with --split");
    }
    return scenes;
}

// The keys the finished shards hold, one shard at a time, checked against this run's order.
class FinishedShards {
  public:
    FinishedShards(std::string folder, int shards) : folder_(std::move(folder)), shards_(shards) {}

    bool exhausted() {
        while (next_ >= keys_.size() && shard_ < shards_) {
            keys_ = shard_sample_keys((fs::path(folder_) / shard_file_name(shard_++)).string());
            next_ = 0;
        }
        return next_ >= keys_.size();
    }
    // Consumes the next key, which must be `expected`.
    void consume(const std::string& expected) {
        if (keys_[next_] != expected)
            throw Error((fs::path(folder_) / shard_file_name(shard_ - 1)).string(),
                        "holds sample " + keys_[next_] + " where this run's order has " + expected +
                            ": the dataset or the settings changed since it was written; "
                            "remove the folder or use another --out");
        ++next_;
        ++samples_;
    }
    long long samples() const { return samples_; }

  private:
    std::string folder_;
    int shards_, shard_ = 0;
    std::vector<std::string> keys_;
    size_t next_ = 0;
    long long samples_ = 0;
};

// One image on its way through the pipeline.
struct ImageTask {
    std::shared_ptr<const SceneData> scene;
    int im_id = 0;
    size_t already_written = 0;  // its first samples are in finished shards
    std::vector<ShardSample> samples;
};

// Writes samples into shards in order, starting a shard when the current one is full.
class ShardSequence {
  public:
    ShardSequence(const ShardSettings& s, int first_index) : s_(s), next_index_(first_index) {}

    void write(const ShardSample& sample) {
        const std::uint64_t bytes = sample.tar_bytes();
        if (s_.max_bytes && bytes + kTarEndBytes > s_.max_bytes)
            throw Error(sample.key, "sample takes " + std::to_string(bytes + kTarEndBytes) +
                                        " bytes in a shard, more than --max-bytes " +
                                        std::to_string(s_.max_bytes));
        if (writer_ &&
            (count_ >= s_.max_count || (s_.max_bytes && writer_->size() + bytes > s_.max_bytes)))
            finish();
        if (!writer_) {
            writer_ = std::make_unique<TarShardWriter>(
                (fs::path(s_.out) / shard_file_name(next_index_)).string());
            count_ = 0;
        }
        for (const ShardMember& m : sample.members)
            writer_->add(sample.key + "." + m.suffix, m.bytes);
        ++count_;
        ++written_;
    }
    void finish() {
        if (!writer_) return;
        bytes_ += writer_->size();
        writer_->finish();
        writer_.reset();
        ++next_index_;
    }
    int shards() const { return next_index_; }
    long long written() const { return written_; }
    std::uint64_t bytes() const { return bytes_; }

  private:
    const ShardSettings& s_;
    int next_index_;
    std::unique_ptr<TarShardWriter> writer_;
    int count_ = 0;
    long long written_ = 0;
    std::uint64_t bytes_ = 0;
};

void check_settings(const ShardSettings& s) {
    if (s.max_count < 1) throw Error("", "--max-count must be at least 1");
    if (s.jobs < 0) throw Error("", "--jobs must be 0 (all cores) or more");
    if (s.order.window_images < 1) throw Error("", "--shuffle-window must be at least 1");
    if (!s.splits.empty() && s.split.empty())
        throw Error(s.splits, "--splits needs --split NAME: which of its splits to shard");
}

}  // namespace

ShardReport shard_dataset(const ShardSettings& s) {
    check_settings(s);
    const std::vector<SceneDir> scenes = selected_scenes(s);
    SampleSource source;
    source.layout.root = s.dataset;
    const CameraJson camera = read_camera_json(source.layout.camera_json());
    source.width = camera.width;
    source.height = camera.height;
    const DatasetObjects objects = read_dataset_objects(s.dataset);
    source.objects = &objects;
    const SplitFilter filter = make_split_filter(s.splits, s.split, objects);

    make_folders(s.out);
    const FolderLock lock(s.out, FolderLock::Wait::Fail);
    remove_shard_temporaries(s.out);
    const Json manifest = shard_manifest(s);
    check_or_start_manifest(s.out, manifest);
    const int kept = count_finished_shards(s.out);
    FinishedShards finished(s.out, kept);

    std::vector<int> counts;
    long long total_images = 0;
    for (const SceneDir& scene : scenes) {
        counts.push_back(scene.images);
        total_images += scene.images;
    }
    if (s.on_start) s.on_start(size_t(total_images));
    const std::vector<std::vector<size_t>> windows = scene_windows(counts, s.order);

    ShardReport report;
    report.shards_kept = kept;
    ShardSequence sequence(s, kept);
    std::unique_ptr<tbb::global_control> threads;
    if (s.jobs > 0)
        threads = std::make_unique<tbb::global_control>(
            tbb::global_control::max_allowed_parallelism, size_t(s.jobs));
    const size_t tokens =
        4 * std::max<size_t>(1, s.jobs > 0 ? size_t(s.jobs) : std::thread::hardware_concurrency());

    // The producer's place: a window's scenes and its images in order.
    size_t window = 0, position = 0;
    std::vector<std::shared_ptr<const SceneData>> window_scenes;
    std::vector<std::pair<size_t, int>> window_images;  // (scene in window, im_id)
    auto load_window = [&](size_t w) {
        window_scenes.assign(windows[w].size(), nullptr);
        tbb::parallel_for(size_t(0), windows[w].size(), [&](size_t i) {
            const SceneDir& dir = scenes[windows[w][i]];
            window_scenes[i] = std::make_shared<const SceneData>(
                read_scene_data(source.layout, dir.split, dir.name));
        });
        std::vector<std::pair<size_t, int>> images;
        for (size_t i = 0; i < window_scenes.size(); ++i)
            for (int im_id : window_scenes[i]->im_ids) images.push_back({i, im_id});
        window_images.clear();
        for (size_t k : seeded_permutation(images.size(), s.order.seed, 1, w))
            window_images.push_back(images[k]);
        position = 0;
    };
    auto keys_of = [&](const SceneData& scene, int im_id) {
        return s.samples == SampleKind::Image
                   ? std::vector<std::string>{image_sample_key(scene.name, im_id)}
                   : instance_sample_keys(scene, im_id, s.crop, nullptr);
    };

    tbb::parallel_pipeline(
        tokens,
        tbb::make_filter<void, std::shared_ptr<ImageTask>>(
            tbb::filter_mode::serial_in_order,
            [&](tbb::flow_control& fc) -> std::shared_ptr<ImageTask> {
                for (;;) {
                    while (position >= window_images.size()) {
                        if (window >= windows.size()) {
                            fc.stop();
                            return nullptr;
                        }
                        load_window(window++);
                    }
                    const auto [i, im_id] = window_images[position++];
                    auto task = std::make_shared<ImageTask>();
                    task->scene = window_scenes[i];
                    task->im_id = im_id;
                    if (!filter.keeps(*task->scene, im_id)) {
                        if (s.on_image) s.on_image();
                        continue;
                    }
                    ++report.images;
                    const std::vector<std::string> keys =
                        s.samples == SampleKind::Image
                            ? keys_of(*task->scene, im_id)
                            : instance_sample_keys(*task->scene, im_id, s.crop, &report.skipped);
                    for (const std::string& key : keys) {
                        if (finished.exhausted()) break;
                        finished.consume(key);
                        ++task->already_written;
                    }
                    return task;
                }
            }) &
            tbb::make_filter<std::shared_ptr<ImageTask>, std::shared_ptr<ImageTask>>(
                tbb::filter_mode::parallel,
                [&](std::shared_ptr<ImageTask> task) {
                    const size_t n = keys_of(*task->scene, task->im_id).size();
                    if (task->already_written >= n) return task;
                    if (s.samples == SampleKind::Image)
                        task->samples.push_back(image_sample(source, *task->scene, task->im_id));
                    else
                        task->samples = instance_samples(source, *task->scene, task->im_id, s.crop);
                    task->samples.erase(task->samples.begin(),
                                        task->samples.begin() + long(task->already_written));
                    return task;
                }) &
            tbb::make_filter<std::shared_ptr<ImageTask>, void>(
                tbb::filter_mode::serial_in_order, [&](std::shared_ptr<ImageTask> task) {
                    for (const ShardSample& sample : task->samples) sequence.write(sample);
                    if (s.on_image) s.on_image();
                }));
    if (!finished.exhausted())
        throw Error(s.out,
                    "its finished shards hold more samples than this run's order has: "
                    "the dataset or the settings changed; remove the folder or use "
                    "another --out");
    sequence.finish();

    report.shards = sequence.shards();
    report.written = sequence.written();
    report.samples = finished.samples() + report.written;
    report.bytes_written = sequence.bytes();
    write_key_to_shard(s.out, report.shards);
    complete_manifest(s.out, manifest, report.shards, report.samples);
    return report;
}

}  // namespace ov9d
