#include "ov9d/shard/shard_dataset.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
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
#include "ov9d/shard/image_stream.h"
#include "ov9d/shard/instance_sample.h"
#include "ov9d/shard/sample_key.h"
#include "ov9d/shard/shard_folder.h"
#include "ov9d/shard/shard_manifest.h"
#include "ov9d/shard/shard_sample.h"
#include "ov9d/shard/shard_sequence.h"
#include "ov9d/shard/split_filter.h"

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
std::vector<std::string> dataset_roots(const ShardSettings& s) {
    return s.units.empty() ? std::vector<std::string>{s.dataset} : s.units;
}

// Every root's scenes, a scene several units share once, with their images counted together,
// in the order of one dataset's scan.
std::vector<SceneDir> scenes_of_roots(const std::vector<std::string>& roots) {
    std::map<std::pair<std::string, std::string>, SceneDir> scenes;
    for (const std::string& root : roots)
        for (const SceneDir& scene : scan_dataset(root).scenes) {
            const auto [it, fresh] = scenes.emplace(std::make_pair(scene.split, scene.name), scene);
            if (fresh) continue;
            it->second.images += scene.images;
            it->second.instances += scene.instances;
        }
    std::vector<SceneDir> list;
    for (auto& [key, scene] : scenes) list.push_back(std::move(scene));
    return list;
}

// The scenes to shard: the split folder asked for (when no splits.json chooses), each scene's
// name fit for keys and unique, since keys carry the scene name only.
std::vector<SceneDir> selected_scenes(const ShardSettings& s) {
    const std::string where = dataset_roots(s).front();
    std::vector<SceneDir> scenes;
    std::set<std::string> folders;
    for (const SceneDir& scene : scenes_of_roots(dataset_roots(s))) {
        folders.insert(scene.split);
        if (s.splits.empty() && !s.split.empty() && scene.split != s.split) continue;
        scenes.push_back(scene);
    }
    if (scenes.empty()) {
        std::string names;
        for (const std::string& f : folders) names += (names.empty() ? "" : ", ") + f;
        throw Error(where, "no split folder \"" + s.split + "\"; it has: " + names);
    }
    std::map<std::string, std::string> folder_of;
    for (const SceneDir& scene : scenes) {
        check_scene_name_for_keys(scene.name);
        const auto [it, fresh] = folder_of.emplace(scene.name, scene.split);
        if (!fresh)
            throw Error(where, "scene " + scene.name + " is in split folders \"" + it->second +
                                   "\" and \"" + scene.split +
                                   "\": sample keys name the scene only; shard one folder "
                                   "at a time with --split");
    }
    return scenes;
}

void check_settings(const ShardSettings& s) {
    if (s.max_count < 1) throw Error("", "--max-count must be at least 1");
    if (s.jobs < 0) throw Error("", "--jobs must be 0 (all cores) or more");
    if (s.order.window_images < 1) throw Error("", "--shuffle-window must be at least 1");
    if (!s.splits.empty() && s.split.empty())
        throw Error(s.splits, "--splits needs --split NAME: which of its splits to shard");
}

// The image's samples not yet in finished shards.
void build_samples(const ShardSettings& s, const SampleSource& source, ImageTask* task) {
    if (s.samples == SampleKind::Image) {
        if (task->already_written == 0)
            task->samples.push_back(image_sample(source, *task->scene, task->im_id));
        return;
    }
    if (task->already_written >=
        instance_sample_keys(*task->scene, task->im_id, s.crop, nullptr).size())
        return;
    task->samples = instance_samples(source, *task->scene, task->im_id, s.crop);
    task->samples.erase(task->samples.begin(), task->samples.begin() + long(task->already_written));
}

// Reads images on the calling thread in order, builds their samples in parallel, writes them
// in order; at most `tokens` images in flight, so memory stays bounded. Tasks travel as raw
// pointers owned here: oneTBB does not destroy the items in flight of a pipeline an exception
// cancels, so items that own memory would leak.
void run_pipeline(const ShardSettings& s, const SampleSource& source, ImageStream* stream,
                  ShardSequence* sequence) {
    const size_t threads =
        s.jobs > 0 ? size_t(s.jobs) : std::max(1u, std::thread::hardware_concurrency());
    const tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, threads);
    std::mutex owned_mutex;
    std::map<ImageTask*, std::shared_ptr<ImageTask>> owned;
    tbb::parallel_pipeline(
        4 * threads,
        tbb::make_filter<void, ImageTask*>(tbb::filter_mode::serial_in_order,
                                           [&](tbb::flow_control& fc) -> ImageTask* {
                                               std::shared_ptr<ImageTask> task =
                                                   stream->next(s.on_image);
                                               if (!task) {
                                                   fc.stop();
                                                   return nullptr;
                                               }
                                               const std::lock_guard<std::mutex> lock(owned_mutex);
                                               return owned.emplace(task.get(), task).first->first;
                                           }) &
            tbb::make_filter<ImageTask*, ImageTask*>(tbb::filter_mode::parallel,
                                                     [&](ImageTask* task) {
                                                         build_samples(s, source, task);
                                                         return task;
                                                     }) &
            tbb::make_filter<ImageTask*, void>(
                tbb::filter_mode::serial_in_order, [&](ImageTask* task) {
                    for (const ShardSample& sample : task->samples) sequence->write(sample);
                    if (s.on_image) s.on_image();
                    const std::lock_guard<std::mutex> lock(owned_mutex);
                    owned.erase(task);
                }));
}

}  // namespace

ShardReport shard_dataset(const ShardSettings& s) {
    check_settings(s);
    const std::vector<SceneDir> scenes = selected_scenes(s);
    std::vector<DatasetLayout> roots;
    for (const std::string& root : dataset_roots(s)) {
        roots.emplace_back();
        roots.back().root = root;
    }
    SampleSource source;
    const CameraJson camera = read_camera_json(roots.front().camera_json());
    source.width = camera.width;
    source.height = camera.height;
    const DatasetObjects objects = read_dataset_objects(dataset_roots(s));
    source.objects = &objects;
    const SplitFilter filter = make_split_filter(s.splits, s.split, objects);

    make_folders(s.out);
    const FolderLock lock(s.out, FolderLock::Wait::Fail);
    remove_shard_temporaries(s.out);
    const Json manifest = shard_manifest(s);
    check_or_start_manifest(s.out, manifest);
    const int kept = count_finished_shards(s.out);
    FinishedShards finished(s.out, kept);

    long long total_images = 0;
    for (const SceneDir& scene : scenes) total_images += scene.images;
    if (s.on_start) s.on_start(size_t(total_images));
    const SampleKeys keys = [&s](const SceneData& scene, int im_id,
                                 std::map<std::string, long long>* skipped) {
        return s.samples == SampleKind::Image
                   ? std::vector<std::string>{image_sample_key(scene.name, im_id)}
                   : instance_sample_keys(scene, im_id, s.crop, skipped);
    };
    ImageStream stream(roots, scenes, s.order, filter, keys, &finished);
    ShardSequence sequence(s.out, kept, s.max_count, s.max_bytes);
    run_pipeline(s, source, &stream, &sequence);
    if (!finished.exhausted())
        throw Error(s.out,
                    "its finished shards hold more samples than this run's order has: "
                    "the dataset or the settings changed; remove the folder or use "
                    "another --out");
    sequence.finish();

    ShardReport report;
    report.shards_kept = kept;
    report.images = stream.images();
    report.skipped = stream.skipped();
    report.shards = sequence.shards();
    report.written = sequence.written();
    report.samples = finished.samples() + report.written;
    report.bytes_written = sequence.bytes();
    write_key_to_shard(s.out, report.shards);
    complete_manifest(s.out, manifest, report.shards, report.samples);
    return report;
}

}  // namespace ov9d
