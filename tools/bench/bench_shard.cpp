// bench_shard: `ov9d shard` throughput (MB of shards written per second) from a warm page cache,
// and its peak memory at two dataset sizes, against `tar -cf` of the same files as the floor.
//
// The dataset: a handful of real frames rendered once by `ov9d render single` (OO3D-9D's
// single-object recipe, 640×480, JPEG RGB, 16-bit depth and NOCS PNGs, masks: --views views of
// each example object), replicated into many scenes of --scene-images images each by hard
// links, with scene_camera/scene_gt/scene_gt_info.json written by ov9d's io writers, so the
// writer reads files of real sizes and real annotations. Everything lives under --work and is
// reused by the next run.
//
// Throughput: shard_dataset() in this process (image samples; instance samples, which decode,
// crop and encode, on a smaller dataset), --jobs threads, one untimed run first (the page
// cache, the thread pool), then the median of --runs; the output folder is removed and the
// disk synced before each run, untimed. The anchor: GNU tar of the same files (hard links
// dereferenced), in the same order, onto the same disk, timed with and without an fsync of the
// archive (ov9d fsyncs every shard), and the disk's own write + fsync rate. Memory: the `ov9d
// shard` command as a child process, peak RSS from wait4(2), at 1× and --memory-factor × the
// scenes, in the dataset's order and with --shuffle-seed (a small --shuffle-window, and the
// default one). A per-stage breakdown on one thread shows where an image's time goes.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench_timing.h"
#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/image_file.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/shard/dataset_objects.h"
#include "ov9d/shard/image_sample.h"
#include "ov9d/shard/instance_crop.h"
#include "ov9d/shard/instance_sample.h"
#include "ov9d/shard/mask_rle.h"
#include "ov9d/shard/scene_data.h"
#include "ov9d/shard/shard_dataset.h"
#include "ov9d/shard/tar_shard_writer.h"

namespace ov9d::bench {
namespace {

namespace fs = std::filesystem;

struct Options {
    std::string work = (fs::temp_directory_path() / "ov9d_bench_shard").string();
    std::string ov9d = OV9D_CLI;
    std::string tar = "tar";
    int views = 10;           // rendered frames per example object
    int scenes = 40;          // replicated scenes of the throughput dataset (1×)
    int scene_images = 100;   // images per replicated scene
    int instance_scenes = 4;  // scenes of the instance-sample dataset (slower: decode + encode)
    int memory_factor = 4;    // the memory runs' larger dataset: this × scenes
    int shuffle_window = 1000;
    int runs = 5;
    int jobs = 2;
    int breakdown_images = 200;
    bool memory = true, breakdown = true, quick = false;
};

constexpr double kMB = 1e6;

// Results the timed loops add into, so that the compiler keeps their work.
volatile std::size_t g_sink = 0;

// ---------------------------------------------------------------------------------------------
// Child processes: argv run directly (no shell), output to a log, rusage from wait4.

struct ChildRun {
    int status = -1;
    double seconds = 0;
    double peak_rss_mib = 0;
    std::string output;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

ChildRun run_child(const std::vector<std::string>& args, const std::string& log) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::fflush(stdout);
    const Clock::time_point t0 = Clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) throw Error(args[0], std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            ::dup2(fd, 1);
            ::dup2(fd, 2);
        }
        ::execvp(argv[0], argv.data());
        _exit(127);
    }
    ChildRun r;
    rusage usage{};
    int status = 0;
    while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    r.seconds = seconds_since(t0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.peak_rss_mib = usage.ru_maxrss / 1024.0;  // KiB on Linux
    r.output = slurp(log);
    return r;
}

ChildRun run_checked(const std::vector<std::string>& args, const std::string& log) {
    ChildRun r = run_child(args, log);
    if (r.status != 0) {
        std::string cmd;
        for (const std::string& a : args) cmd += a + " ";
        throw Error(log,
                    "`" + cmd + "` exited with " + std::to_string(r.status) + ":\n" + r.output);
    }
    return r;
}

void fsync_file(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) throw Error(path, "cannot fsync");
    ::close(fd);
}

std::uint64_t folder_bytes(const std::string& folder, const std::string& ext = "") {
    std::uint64_t bytes = 0;
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(folder, ec))
        if (e.is_regular_file() && (ext.empty() || e.path().extension() == ext))
            bytes += e.file_size();
    return bytes;
}

void remove_and_sync(const std::string& path) {
    fs::remove_all(path);
    ::sync();
}

// ---------------------------------------------------------------------------------------------
// The dataset.

const std::string kMarker = ".bench_shard_complete";

bool marker_says(const std::string& folder, const std::string& text) {
    return fs::exists(fs::path(folder) / kMarker) && slurp(folder + "/" + kMarker) == text;
}

void write_marker(const std::string& folder, const std::string& text) {
    std::ofstream(fs::path(folder) / kMarker) << text;
}

// The real frames: `ov9d render single` of the example objects, once.
std::string base_dataset(const Options& opt) {
    const std::string base = opt.work + "/base";
    const std::string sig = "views " + std::to_string(opt.views) + "\n";
    if (marker_says(base, sig)) return base;
    fs::remove_all(base);
    fs::create_directories(opt.work + "/logs");
    std::printf("rendering the base frames: %d views × the example objects (once) ...\n",
                opt.views);
    const std::string src = OV9D_SOURCE_DIR;
    const ChildRun r = run_checked(
        {opt.ov9d, "render", "single", "--objects", src + "/examples/objects", "--recipe",
         src + "/scenes/oo3d9d_single.json", "--annotations", src + "/annotations", "--views",
         std::to_string(opt.views), "--out", base, "--jobs", std::to_string(opt.jobs)},
        opt.work + "/logs/render.log");
    std::printf("  rendered in %.0f s\n", r.seconds);
    write_marker(base, sig);
    return base;
}

void link_into(const std::string& from, const std::string& to) {
    fs::create_directories(fs::path(to).parent_path());
    fs::create_hard_link(from, to);
}

struct BaseScene {
    SceneDir dir;
    SceneCameras cameras;
    SceneGt gt;
    SceneGtInfos info;
    std::vector<int> im_ids;
};

// `scenes` scenes of `images` images each, cycling through the base scenes and their frames.
std::string replicated_dataset(const Options& opt, const std::string& base, int scenes,
                               int images) {
    const std::string dst =
        opt.work + "/dataset_" + std::to_string(scenes) + "x" + std::to_string(images);
    const std::string sig = "base views " + std::to_string(opt.views) + ", " +
                            std::to_string(scenes) + " scenes × " + std::to_string(images) +
                            " images\n";
    if (marker_says(dst, sig)) return dst;
    fs::remove_all(dst);
    const Clock::time_point t0 = Clock::now();
    DatasetLayout from, to;
    from.root = base;
    to.root = dst;
    std::vector<BaseScene> bases;
    for (const SceneDir& dir : scan_dataset(base).scenes) {
        BaseScene b{dir,
                    read_scene_camera(from.scene_file(dir.split, dir.name, "scene_camera.json")),
                    read_scene_gt(from.scene_file(dir.split, dir.name, "scene_gt.json")),
                    read_scene_gt_info(from.scene_file(dir.split, dir.name, "scene_gt_info.json")),
                    {}};
        for (const auto& [id, cam] : b.cameras) b.im_ids.push_back(id);
        bases.push_back(std::move(b));
    }
    fs::create_directories(dst);
    for (const char* f :
         {"camera.json", "class_list.json", "objects.json", "models_info_with_symmetry.json"})
        if (fs::exists(fs::path(base) / f)) link_into(base + "/" + f, dst + "/" + f);
    for (const auto& e : fs::directory_iterator(from.models_dir()))
        link_into(e.path().string(), (fs::path(to.models_dir()) / e.path().filename()).string());

    for (int k = 0; k < scenes; ++k) {
        const BaseScene& b = bases[size_t(k) % bases.size()];
        const std::string& split = b.dir.split;
        char suffix[16];
        std::snprintf(suffix, sizeof suffix, "_%04d", k / int(bases.size()));
        const std::string name = b.dir.name + suffix;
        SceneCameras cameras;
        SceneGt gt;
        SceneGtInfos info;
        for (int i = 0; i < images; ++i) {
            const int src = b.im_ids[size_t(i) % b.im_ids.size()];
            const std::string rgb = find_rgb_path(from, split, b.dir.name, src);
            link_into(rgb, to.image_path(split, name, "rgb", i, fs::path(rgb).extension()));
            link_into(from.depth_path(split, b.dir.name, src), to.depth_path(split, name, i));
            if (fs::exists(from.nocs_path(split, b.dir.name, src)))
                link_into(from.nocs_path(split, b.dir.name, src), to.nocs_path(split, name, i));
            const auto g = b.gt.find(src);
            const size_t n = g == b.gt.end() ? 0 : g->second.size();
            for (size_t j = 0; j < n; ++j)
                for (const char* folder : {"mask", "mask_visib"})
                    link_into(from.mask_path(split, b.dir.name, folder, src, int(j)),
                              to.mask_path(split, name, folder, i, int(j)));
            cameras[i] = b.cameras.at(src);
            if (n) {
                gt[i] = g->second;
                info[i] = b.info.at(src);
            }
        }
        write_scene_camera(to.scene_file(split, name, "scene_camera.json"), cameras);
        write_scene_gt(to.scene_file(split, name, "scene_gt.json"), gt);
        write_scene_gt_info(to.scene_file(split, name, "scene_gt_info.json"), info);
    }
    write_marker(dst, sig);
    std::printf("replicated %d scenes × %d images into %s in %.1f s\n", scenes, images, dst.c_str(),
                seconds_since(t0));
    return dst;
}

// The files a BOP-webdataset conversion reads for every image (and the scenes' JSON), in the
// shard writer's order: per scene, per image rgb, depth, nocs, masks. Paths relative to root.
std::vector<std::string> dataset_files(const std::string& root) {
    DatasetLayout layout;
    layout.root = root;
    std::vector<std::string> files;
    auto rel = [&](const std::string& p) { return fs::relative(p, root).string(); };
    for (const SceneDir& dir : scan_dataset(root).scenes) {
        const SceneData scene = read_scene_data(layout, dir.split, dir.name);
        for (const char* f : {"scene_camera.json", "scene_gt.json", "scene_gt_info.json"})
            files.push_back(rel(layout.scene_file(dir.split, dir.name, f)));
        for (int id : scene.im_ids) {
            files.push_back(rel(find_rgb_path(layout, dir.split, dir.name, id)));
            files.push_back(rel(layout.depth_path(dir.split, dir.name, id)));
            if (fs::exists(layout.nocs_path(dir.split, dir.name, id)))
                files.push_back(rel(layout.nocs_path(dir.split, dir.name, id)));
            for (const char* folder : {"mask", "mask_visib"})
                for (size_t g = 0; g < scene.instances(id).size(); ++g)
                    files.push_back(rel(layout.mask_path(dir.split, dir.name, folder, id, int(g))));
        }
    }
    return files;
}

std::uint64_t files_bytes(const std::string& root, const std::vector<std::string>& files) {
    std::uint64_t bytes = 0;
    for (const std::string& f : files) bytes += fs::file_size(fs::path(root) / f);
    return bytes;
}

// ---------------------------------------------------------------------------------------------
// Measurements.

struct Row {
    std::string mode;
    long long images = 0, samples = 0;
    std::uint64_t read = 0, written = 0;
    RunTimes times;
    double peak_rss_mib = -1;
    double others_pct = 0;
    double mb_per_s() const { return times.median() > 0 ? written / kMB / times.median() : 0; }
};

Row time_shard(const Options& opt, const std::string& dataset, SampleKind kind,
               std::uint64_t read_bytes) {
    ShardSettings s;
    s.dataset = dataset;
    s.out = opt.work + "/out_inprocess";
    s.samples = kind;
    s.jobs = opt.jobs;
    Row row;
    row.mode = std::string("ov9d shard, ") + sample_kind_name(kind) + " samples";
    row.read = read_bytes;
    auto once = [&] {
        remove_and_sync(s.out);
        const Clock::time_point t0 = Clock::now();
        const ShardReport r = shard_dataset(s);
        const double dt = seconds_since(t0);
        row.images = r.images;
        row.samples = r.samples;
        row.written = r.bytes_written;
        return dt;
    };
    once();  // warm: page cache, thread pool, the output folder's blocks
    const OthersLoad others;
    for (int i = 0; i < opt.runs; ++i) row.times.seconds.push_back(once());
    row.others_pct = others.percent();
    remove_and_sync(s.out);
    return row;
}

// GNU tar of the same files onto the same disk; `with_fsync` adds an fsync of the archive (ov9d
// fsyncs each shard before renaming it into place).
Row time_tar(const Options& opt, const std::string& root, const std::vector<std::string>& files,
             bool with_fsync, long long images) {
    const std::string list = opt.work + "/tar_files.txt";
    {
        std::ofstream out(list);
        for (const std::string& f : files) out << f << "\n";
    }
    const std::string archive = opt.work + "/out_tar.tar";
    Row row;
    row.mode = with_fsync ? "tar -cf + fsync (anchor)" : "tar -cf, no fsync";
    row.images = images;
    row.samples = images;
    row.read = files_bytes(root, files);
    auto once = [&] {
        remove_and_sync(archive);
        const Clock::time_point t0 = Clock::now();
        const ChildRun r =
            run_checked({opt.tar, "-cf", archive, "--hard-dereference", "-C", root, "-T", list},
                        opt.work + "/logs/tar.log");
        if (with_fsync) fsync_file(archive);
        const double dt = seconds_since(t0);
        row.peak_rss_mib = r.peak_rss_mib;
        row.written = fs::file_size(archive);
        return dt;
    };
    once();
    const OthersLoad others;
    for (int i = 0; i < opt.runs; ++i) row.times.seconds.push_back(once());
    row.others_pct = others.percent();
    remove_and_sync(archive);
    return row;
}

// The disk's own rate: `bytes` of random data written in 1 MiB calls, then fsync.
Row time_disk(const Options& opt, std::uint64_t bytes) {
    std::vector<char> block(1 << 20);
    std::mt19937_64 rng(1);
    for (size_t i = 0; i + 8 <= block.size(); i += 8) {
        const std::uint64_t v = rng();
        std::memcpy(&block[i], &v, 8);
    }
    const std::string path = opt.work + "/out_disk.bin";
    Row row;
    row.mode = "disk: write(2) 1 MiB blocks + fsync";
    row.written = bytes;
    auto once = [&] {
        remove_and_sync(path);
        const Clock::time_point t0 = Clock::now();
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0) throw Error(path, "cannot create");
        for (std::uint64_t done = 0; done < bytes; done += block.size()) {
            block[0] = char(done >> 20);  // no two blocks alike
            if (::write(fd, block.data(), block.size()) != ssize_t(block.size()))
                throw Error(path, "write failed");
        }
        if (::fsync(fd) != 0) throw Error(path, "fsync failed");
        ::close(fd);
        return seconds_since(t0);
    };
    once();
    const OthersLoad others;
    for (int i = 0; i < opt.runs; ++i) row.times.seconds.push_back(once());
    row.others_pct = others.percent();
    remove_and_sync(path);
    return row;
}

struct MemoryRow {
    std::string dataset, mode;
    long long images = 0, samples = 0;
    std::uint64_t written = 0;
    double seconds = 0, peak_rss_mib = 0, others_pct = 0;
};

// "shard: 4000 images → 4000 image samples in 4 shards ..." → images, samples.
void parse_counts(const std::string& output, long long* images, long long* samples) {
    const size_t at = output.rfind("shard: ");
    if (at == std::string::npos ||
        std::sscanf(output.c_str() + at, "shard: %lld images \xe2\x86\x92 %lld", images, samples) !=
            2)
        throw Error("ov9d shard", "no summary line in its output:\n" + output);
}

MemoryRow memory_run(const Options& opt, const std::string& dataset, const std::string& label,
                     const std::string& mode, const std::vector<std::string>& extra) {
    const std::string out = opt.work + "/out_cli";
    std::vector<std::string> args = {opt.ov9d, "shard", "--dataset", dataset,
                                     "--out",  out,     "--jobs",    std::to_string(opt.jobs)};
    args.insert(args.end(), extra.begin(), extra.end());
    remove_and_sync(out);
    const OthersLoad others;
    const ChildRun r = run_checked(args, opt.work + "/logs/shard_cli.log");
    MemoryRow row;
    row.others_pct = others.percent();
    row.dataset = label;
    row.mode = mode;
    row.seconds = r.seconds;
    row.peak_rss_mib = r.peak_rss_mib;
    row.written = folder_bytes(out, ".tar");
    parse_counts(r.output, &row.images, &row.samples);
    remove_and_sync(out);
    return row;
}

// ---------------------------------------------------------------------------------------------
// Where an image's time goes: each stage of a sample on one thread, warm cache, µs per image.

struct Stage {
    std::string name;
    double us_per_image = 0;
};

template <typename Fn>
double us_per_item(int items, Fn&& fn) {
    for (int i = 0; i < std::min(items, 10); ++i) fn(i);  // warm
    std::vector<double> per;
    for (int rep = 0; rep < 3; ++rep) {
        const Clock::time_point t0 = Clock::now();
        for (int i = 0; i < items; ++i) fn(i);
        per.push_back(seconds_since(t0) * 1e6 / items);
    }
    std::sort(per.begin(), per.end());
    return per[1];
}

struct BreakdownImage {
    std::shared_ptr<const SceneData> scene;
    int im_id = 0;
};

std::vector<Stage> breakdown_image(const Options& opt, const std::string& dataset,
                                   double* sample_bytes) {
    SampleSource source;
    DatasetLayout L;
    L.root = dataset;
    const CameraJson camera = read_camera_json(L.camera_json());
    source.width = camera.width;
    source.height = camera.height;
    const DatasetObjects objects = read_dataset_objects(dataset);
    source.objects = &objects;
    // The same number of images from every scene (every object), as the dataset has them.
    std::vector<BreakdownImage> images;
    const std::vector<SceneDir> dirs = scan_dataset(dataset).scenes;
    const int per_scene = std::max(1, opt.breakdown_images / int(dirs.size()));
    for (const SceneDir& dir : dirs) {
        auto scene = std::make_shared<const SceneData>(read_scene_data(L, dir.split, dir.name));
        for (size_t k = 0; k < scene->im_ids.size() && int(k) < per_scene; ++k)
            images.push_back({scene, scene->im_ids[k]});
    }
    const int n = int(images.size());
    auto file = [&](int i, const char* what) {
        const SceneData& s = *images[i].scene;
        const int id = images[i].im_id;
        if (std::strcmp(what, "rgb") == 0) return find_rgb_path(L, s.split, s.name, id);
        if (std::strcmp(what, "depth") == 0) return L.depth_path(s.split, s.name, id);
        return L.nocs_path(s.split, s.name, id);
    };
    auto masks = [&](int i, const std::function<void(const std::string&)>& fn) {
        const SceneData& s = *images[i].scene;
        const int id = images[i].im_id;
        for (const char* folder : {"mask", "mask_visib"})
            for (size_t g = 0; g < s.instances(id).size(); ++g)
                fn(L.mask_path(s.split, s.name, folder, id, int(g)));
    };
    int same = 0, pairs = 0;  // mask_visib byte-identical to mask (no occluder)
    for (int i = 0; i < n; ++i) {
        const SceneData& s = *images[i].scene;
        for (size_t g = 0; g < s.instances(images[i].im_id).size(); ++g, ++pairs)
            same += read_file(L.mask_path(s.split, s.name, "mask", images[i].im_id, int(g))) ==
                    read_file(L.mask_path(s.split, s.name, "mask_visib", images[i].im_id, int(g)));
    }
    std::printf("\nmask_visib PNG byte-identical to mask PNG for %d of %d instances\n", same,
                pairs);

    std::vector<Stage> stages;
    std::size_t sink = 0;
    stages.push_back({"read rgb + depth + nocs files (bytes)", us_per_item(n, [&](int i) {
                          for (const char* w : {"rgb", "depth", "nocs"})
                              sink += read_file(file(i, w)).size();
                      })});
    stages.push_back({"read the 2 mask PNG files (bytes)", us_per_item(n, [&](int i) {
                          masks(i, [&](const std::string& p) { sink += read_file(p).size(); });
                      })});
    // RLE right after its decode, as image_sample() does (the mask still in cache): the time
    // of decode + RLE less the decode's.
    const double decode_us = us_per_item(n, [&](int i) {
        masks(i, [&](const std::string& p) { sink += read_mask_png(p).pixels.size(); });
    });
    const double decode_rle_us = us_per_item(n, [&](int i) {
        masks(i, [&](const std::string& p) {
            sink += encode_mask_rle(read_mask_png(p)).counts.size();
        });
    });
    stages.push_back({"decode the 2 mask PNGs (read_mask_png)", decode_us});
    stages.push_back({"RLE-encode the 2 masks (encode_mask_rle; decode + RLE − decode)",
                      decode_rle_us - decode_us});
    std::vector<std::vector<MaskRle>> rles(n);
    for (int i = 0; i < n; ++i)
        masks(i,
              [&](const std::string& p) { rles[i].push_back(encode_mask_rle(read_mask_png(p))); });
    stages.push_back(
        {"RLE → JSON text, 2 masks (to_json + dump_bop_json)", us_per_item(n, [&](int i) {
             for (const MaskRle& rle : rles[i])
                 sink += dump_bop_json(Json{{"0", to_json(rle)}}).size();
         })});
    std::vector<ShardSample> samples;
    for (int i = 0; i < n; ++i)
        samples.push_back(image_sample(source, *images[i].scene, images[i].im_id));
    stages.push_back(
        {"whole image_sample() (all of the above + JSON members)", us_per_item(n, [&](int i) {
             sink += image_sample(source, *images[i].scene, images[i].im_id).members.size();
         })});
    double bytes = 0;
    for (const ShardSample& s : samples) bytes += double(s.tar_bytes());
    *sample_bytes = bytes / n;
    const std::string shard = opt.work + "/out_breakdown.tar";
    {
        // The writer's serial stage: libarchive's members into the temporary (no fsync), then
        // finish(): close, fsync, rename.
        std::vector<double> add, finish;
        for (int rep = 0; rep < 3; ++rep) {
            TarShardWriter writer(shard);
            const Clock::time_point t0 = Clock::now();
            for (const ShardSample& s : samples)
                for (const ShardMember& m : s.members) writer.add(s.key + "." + m.suffix, m.bytes);
            add.push_back(seconds_since(t0) * 1e6 / n);
            const Clock::time_point t1 = Clock::now();
            writer.finish();
            finish.push_back(seconds_since(t1) * 1e6 / n);
            fs::remove(shard);
            ::sync();
        }
        std::sort(add.begin(), add.end());
        std::sort(finish.begin(), finish.end());
        stages.push_back({"TarShardWriter::add of the sample's members (serial stage)", add[1]});
        stages.push_back({"TarShardWriter::finish (close, fsync, rename), per image", finish[1]});
    }
    g_sink = g_sink + sink;
    return stages;
}

std::vector<Stage> breakdown_instance(const Options& opt, const std::string& dataset) {
    DatasetLayout L;
    L.root = dataset;
    SampleSource source;
    const CameraJson camera = read_camera_json(L.camera_json());
    source.width = camera.width;
    source.height = camera.height;
    const DatasetObjects objects = read_dataset_objects(dataset);
    source.objects = &objects;
    const InstanceCropSettings crop;
    std::vector<BreakdownImage> images;
    const int want = std::max(10, opt.breakdown_images / 4);
    const std::vector<SceneDir> dirs = scan_dataset(dataset).scenes;
    const int per_scene = std::max(1, want / int(dirs.size()));
    for (const SceneDir& dir : dirs) {
        auto scene = std::make_shared<const SceneData>(read_scene_data(L, dir.split, dir.name));
        int taken = 0;
        for (int id : scene->im_ids)
            if (taken < per_scene && !scene->instances(id).empty() &&
                instance_crop_skip_reason(scene->info(id, 0), crop).empty()) {
                images.push_back({scene, id});
                ++taken;
            }
    }
    const int n = int(images.size());
    auto path = [&](int i, const char* what) {
        const SceneData& s = *images[i].scene;
        const int id = images[i].im_id;
        if (std::strcmp(what, "rgb") == 0) return find_rgb_path(L, s.split, s.name, id);
        if (std::strcmp(what, "depth") == 0) return L.depth_path(s.split, s.name, id);
        return L.nocs_path(s.split, s.name, id);
    };
    auto box = [&](int i) {
        return instance_crop_box(images[i].scene->info(images[i].im_id, 0).bbox_visib, crop);
    };
    std::vector<Rgb8Image> rgb;
    std::vector<DepthImage> depth;
    std::vector<NocsPngImage> nocs;
    for (int i = 0; i < n; ++i) {
        rgb.push_back(read_rgb_image(path(i, "rgb")));
        depth.push_back(read_depth_png(path(i, "depth")));
        nocs.push_back(read_nocs_png(path(i, "nocs")));
    }
    const int side = crop.out_size;
    std::vector<Rgb8Image> crgb;
    std::vector<DepthImage> cdepth, cnocs;
    for (int i = 0; i < n; ++i) {
        crgb.push_back(crop_bilinear(rgb[i], box(i), side));
        cdepth.push_back(crop_nearest(depth[i], box(i), side));
        cnocs.push_back(crop_nearest(nocs[i], box(i), side));
    }
    std::size_t sink = 0;
    std::vector<Stage> stages;
    stages.push_back({"decode rgb JPEG (read_rgb_image)", us_per_item(n, [&](int i) {
                          sink += read_rgb_image(path(i, "rgb")).pixels.size();
                      })});
    stages.push_back({"decode depth PNG", us_per_item(n, [&](int i) {
                          sink += read_depth_png(path(i, "depth")).pixels.size();
                      })});
    stages.push_back({"decode NOCS PNG (16-bit RGB)", us_per_item(n, [&](int i) {
                          sink += read_nocs_png(path(i, "nocs")).pixels.size();
                      })});
    stages.push_back(
        {"crop rgb (bilinear) + depth + NOCS (nearest) to 480²", us_per_item(n, [&](int i) {
             sink += crop_bilinear(rgb[i], box(i), side).pixels.size();
             sink += crop_nearest(depth[i], box(i), side).pixels.size();
             sink += crop_nearest(nocs[i], box(i), side).pixels.size();
         })});
    stages.push_back({"encode rgb crop PNG", us_per_item(n, [&](int i) {
                          sink += encode_png_fast(crgb[i], "rgb", "bench").size();
                      })});
    stages.push_back({"encode depth crop PNG", us_per_item(n, [&](int i) {
                          sink += encode_png_fast(cdepth[i], "depth", "bench").size();
                      })});
    stages.push_back({"encode NOCS crop PNG", us_per_item(n, [&](int i) {
                          sink += encode_png_fast(cnocs[i], "nocs", "bench").size();
                      })});
    stages.push_back(
        {"2 masks: decode + crop + RLE + JSON", us_per_item(n, [&](int i) {
             const SceneData& s = *images[i].scene;
             for (const char* folder : {"mask", "mask_visib"}) {
                 const MaskImage m = crop_nearest(
                     read_mask_png(L.mask_path(s.split, s.name, folder, images[i].im_id, 0)),
                     box(i), side);
                 sink += dump_bop_json(Json{{"0", to_json(encode_mask_rle(m))}}).size();
             }
         })});
    stages.push_back(
        {"whole instance_samples()", us_per_item(n, [&](int i) {
             sink += instance_samples(source, *images[i].scene, images[i].im_id, crop).size();
         })});
    g_sink = g_sink + sink;
    return stages;
}

std::string mb(std::uint64_t bytes) {
    return fmt(bytes / kMB, 4);
}

void print_rows(const std::vector<Row>& rows) {
    Table table({"mode", "images", "samples", "MB read", "MB written", "s (median)", "s (min–max)",
                 "images/s", "MB/s written", "peak RSS MiB", "others %"});
    for (const Row& r : rows) {
        const auto [lo, hi] = std::minmax_element(r.times.seconds.begin(), r.times.seconds.end());
        table.add({r.mode, r.images ? std::to_string(r.images) : "",
                   r.samples ? std::to_string(r.samples) : "", r.read ? mb(r.read) : "",
                   mb(r.written), fmt(r.times.median(), 3), fmt(*lo, 3) + "–" + fmt(*hi, 3),
                   r.images ? fmt(r.images / r.times.median(), 4) : "", fmt(r.mb_per_s(), 3),
                   r.peak_rss_mib >= 0 ? fmt(r.peak_rss_mib, 4) : "", fmt(r.others_pct, 2)});
        print_bench_line("shard", {{"mode", "\"" + r.mode + "\""},
                                   {"images", std::to_string(r.images)},
                                   {"samples", std::to_string(r.samples)},
                                   {"mb_read", fmt(r.read / kMB, 5)},
                                   {"mb_written", fmt(r.written / kMB, 5)},
                                   {"seconds", fmt(r.times.median(), 4)},
                                   {"mb_per_s", fmt(r.mb_per_s(), 4)},
                                   {"peak_rss_mib", fmt(r.peak_rss_mib, 4)},
                                   {"runs", std::to_string(r.times.runs())},
                                   {"others_pct", fmt(r.others_pct, 2)}});
    }
    table.print();
}

int run(Options opt) {
    if (opt.quick) {
        opt.scenes = 8;
        opt.scene_images = 50;
        opt.instance_scenes = 2;
        opt.runs = 2;
        opt.breakdown_images = 20;
        opt.views = std::min(opt.views, 4);
        opt.shuffle_window = 100;
        opt.work += "_quick";
    }
    fs::create_directories(opt.work + "/logs");
    std::printf("# bench_shard  (--jobs %d, %d runs, work %s; load average %.2f)\n", opt.jobs,
                opt.runs, opt.work.c_str(), load_average_1min());
    const OthersLoad all;
    const std::string base = base_dataset(opt);
    const std::string data = replicated_dataset(opt, base, opt.scenes, opt.scene_images);
    const std::string inst = replicated_dataset(opt, base, opt.instance_scenes, opt.scene_images);
    const std::vector<std::string> files = dataset_files(data);
    const std::vector<std::string> inst_files = dataset_files(inst);
    const std::uint64_t data_read = files_bytes(data, files);
    const std::uint64_t inst_read = files_bytes(inst, inst_files);
    const long long data_images = (long long)opt.scenes * opt.scene_images;
    std::printf(
        "dataset: %s, %lld images, %.1f MB of image files and scene JSON (%.1f kB per "
        "image; %zu distinct frames, hard-linked)\n",
        data.c_str(), data_images, data_read / kMB, data_read / 1e3 / data_images,
        size_t(scan_dataset(base).images));

    // Memory first: its rows also give the throughput table's peak RSS.
    std::vector<MemoryRow> memory;
    if (opt.memory) {
        const int big_scenes = opt.scenes * opt.memory_factor;
        const std::string big = replicated_dataset(opt, base, big_scenes, opt.scene_images);
        const std::string window = std::to_string(opt.shuffle_window);
        auto label = [&](int scenes) {
            return std::to_string(scenes) + " scenes × " + std::to_string(opt.scene_images);
        };
        {
            const ChildRun v = run_checked({opt.ov9d, "--version"}, opt.work + "/logs/version.log");
            memory.push_back(
                {"-", "ov9d --version (libraries alone)", 0, 0, 0, v.seconds, v.peak_rss_mib, 0});
        }
        for (const auto& [ds, scenes] : {std::pair{data, opt.scenes}, std::pair{big, big_scenes}}) {
            memory.push_back(memory_run(opt, ds, label(scenes), "image, dataset order", {}));
            memory.push_back(memory_run(opt, ds, label(scenes),
                                        "image, --shuffle-seed 1 --shuffle-window " + window,
                                        {"--shuffle-seed", "1", "--shuffle-window", window}));
            memory.push_back(memory_run(opt, ds, label(scenes),
                                        "image, --shuffle-seed 1 (window 20000)",
                                        {"--shuffle-seed", "1"}));
        }
        const int big_inst = opt.instance_scenes * opt.memory_factor;
        const std::string inst_big = replicated_dataset(opt, base, big_inst, opt.scene_images);
        for (const auto& [ds, scenes] :
             {std::pair{inst, opt.instance_scenes}, std::pair{inst_big, big_inst}})
            memory.push_back(memory_run(opt, ds, label(scenes), "instance, dataset order",
                                        {"--samples", "instance"}));
    }
    auto cli_rss = [&](const std::string& label, const std::string& mode) {
        for (const MemoryRow& m : memory)
            if (m.dataset == label && m.mode == mode) return m.peak_rss_mib;
        return -1.0;
    };

    std::vector<Row> rows;
    rows.push_back(time_shard(opt, data, SampleKind::Image, data_read));
    rows.back().peak_rss_mib =
        cli_rss(std::to_string(opt.scenes) + " scenes × " + std::to_string(opt.scene_images),
                "image, dataset order");
    rows.push_back(time_tar(opt, data, files, true, data_images));
    rows.push_back(time_tar(opt, data, files, false, data_images));
    rows.push_back(time_disk(opt, rows[0].written));
    rows.push_back(time_shard(opt, inst, SampleKind::Instance, inst_read));
    rows.back().peak_rss_mib = cli_rss(
        std::to_string(opt.instance_scenes) + " scenes × " + std::to_string(opt.scene_images),
        "instance, dataset order");
    rows.push_back(
        time_tar(opt, inst, inst_files, true, (long long)opt.instance_scenes * opt.scene_images));
    rows.back().mode = "tar -cf + fsync, the instance dataset";

    std::printf(
        "\nThroughput (warm page cache, --jobs %d, median of %d runs after an untimed one; "
        "MB = 10^6 bytes; peak RSS of the `ov9d shard` command on the same dataset, "
        "and of tar):\n",
        opt.jobs, opt.runs);
    print_rows(rows);

    if (!memory.empty()) {
        std::printf(
            "Peak memory of the `ov9d shard` command (child process, wait4 ru_maxrss; one "
            "run each):\n");
        Table table({"dataset", "mode", "images", "samples", "MB written", "s", "MB/s",
                     "peak RSS MiB", "others %"});
        for (const MemoryRow& m : memory) {
            table.add({m.dataset, m.mode, m.images ? std::to_string(m.images) : "",
                       m.samples ? std::to_string(m.samples) : "", m.written ? mb(m.written) : "",
                       fmt(m.seconds, 3), m.written ? fmt(m.written / kMB / m.seconds, 3) : "",
                       fmt(m.peak_rss_mib, 4), fmt(m.others_pct, 2)});
            print_bench_line("shard_memory", {{"dataset", "\"" + m.dataset + "\""},
                                              {"mode", "\"" + m.mode + "\""},
                                              {"images", std::to_string(m.images)},
                                              {"samples", std::to_string(m.samples)},
                                              {"mb_written", fmt(m.written / kMB, 5)},
                                              {"seconds", fmt(m.seconds, 4)},
                                              {"peak_rss_mib", fmt(m.peak_rss_mib, 4)},
                                              {"others_pct", fmt(m.others_pct, 2)}});
        }
        table.print();
    }

    if (opt.breakdown) {
        double sample_bytes = 0;
        const OthersLoad others;
        const std::vector<Stage> image_stages = breakdown_image(opt, data, &sample_bytes);
        const std::vector<Stage> instance_stages = breakdown_instance(opt, inst);
        std::printf(
            "Where the time goes, one thread, warm cache (µs per image; an image sample "
            "is %.1f kB in the shard; other processes used %.0f%% of the CPUs "
            "meanwhile):\n",
            sample_bytes / 1e3, others.percent());
        for (const auto* stages : {&image_stages, &instance_stages}) {
            const bool image = stages == &image_stages;
            double whole = 0;
            for (const Stage& s : *stages)
                if (s.name.rfind("whole ", 0) == 0) whole = s.us_per_image;
            std::vector<std::string> header = {
                image ? "image sample stage" : "instance sample stage", "µs per image",
                "% of the whole sample"};
            if (image) header.push_back("MB/s if alone on 1 core");
            Table table(header);
            for (const Stage& s : *stages) {
                std::vector<std::string> row = {s.name, fmt(s.us_per_image, 4),
                                                fmt(100 * s.us_per_image / whole, 3)};
                if (image) row.push_back(fmt(sample_bytes / s.us_per_image, 4));
                table.add(row);
                print_bench_line("shard_stage", {{"stage", "\"" + s.name + "\""},
                                                 {"us_per_image", fmt(s.us_per_image, 4)}});
            }
            table.print();
        }
    }
    std::printf("other processes used %.0f%% of the CPUs meanwhile; load average %.2f\n",
                all.percent(), load_average_1min());
    return 0;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    using namespace ov9d::bench;
    Options opt;
    CLI::App app(
        "bench_shard: `ov9d shard` MB/s from a warm cache, peak memory at two dataset "
        "sizes, against tar of the same files");
    app.add_option("--work", opt.work, "folder for the datasets (kept and reused) and outputs");
    app.add_option("--ov9d", opt.ov9d, "the ov9d command line (default: this build's)");
    app.add_option("--tar", opt.tar, "GNU tar");
    app.add_option("--views", opt.views, "rendered frames per example object");
    app.add_option("--scenes", opt.scenes, "scenes of the throughput dataset");
    app.add_option("--scene-images", opt.scene_images, "images per scene");
    app.add_option("--instance-scenes", opt.instance_scenes, "scenes of the instance dataset");
    app.add_option("--memory-factor", opt.memory_factor, "the larger memory dataset: × scenes");
    app.add_option("--shuffle-window", opt.shuffle_window, "window of the shuffled memory runs");
    app.add_option("--runs", opt.runs, "timed runs (median)");
    app.add_option("--jobs", opt.jobs, "threads of the shard writer, and of the render");
    app.add_option("--breakdown-images", opt.breakdown_images, "images of the stage breakdown");
    app.add_flag("!--no-memory", opt.memory, "skip the memory runs");
    app.add_flag("!--no-breakdown", opt.breakdown, "skip the stage breakdown");
    app.add_flag("--quick", opt.quick, "smoke test: a small dataset, 2 runs");
    CLI11_PARSE(app, argc, argv);
    try {
        return run(opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
