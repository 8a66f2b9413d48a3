#include "killed_runs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <random>
#include <sstream>
#include <thread>

#include "file_tree.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"
#include "process_kill.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool is_record_name(const std::string& name) {
    return name.size() == 11 && name.compare(6, 5, ".json") == 0 &&
           std::all_of(name.begin(), name.begin() + 6, [](char c) { return c >= '0' && c <= '9'; });
}

std::string six_digits(int n) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d", n);
    return name;
}

template <class Read>
void expect_whole(const fs::path& record, const std::string& what, int width, int height,
                  Read read) {
    try {
        const auto image = read();
        EXPECT_EQ(image.width, width) << what;
        EXPECT_EQ(image.height, height) << what;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "frame " << record << " is recorded done but its " << what
                      << " is not whole: " << e.what();
    }
}

}  // namespace

std::vector<std::string> temporaries(const fs::path& root) {
    std::vector<std::string> found;
    std::error_code ec;
    if (!fs::is_directory(root, ec)) return found;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        const std::string name = e.path().filename().string();
        if (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos)
            found.push_back(fs::relative(e.path(), root).generic_string());
    }
    return found;
}

std::vector<fs::path> frame_records(const fs::path& root) {
    std::vector<fs::path> records;
    const fs::path frames = root / ".ov9d" / "frames";
    std::error_code ec;
    if (!fs::is_directory(frames, ec)) return records;
    // ov9d may be writing there: no throwing on files that come and go.
    for (auto it = fs::recursive_directory_iterator(frames, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        std::error_code type_ec;
        if (it->is_regular_file(type_ec) && is_record_name(it->path().filename().string()))
            records.push_back(fs::relative(it->path(), frames, type_ec));
    }
    std::sort(records.begin(), records.end());
    return records;
}

int expect_recorded_frames_whole(const fs::path& root, int width, int height) {
    const std::vector<fs::path> records = frame_records(root);
    for (const fs::path& rel : records) {
        auto part = rel.begin();
        const std::string split = (part++)->string();
        const std::string scene = (part++)->string();
        const std::string im = rel.stem().string();
        const fs::path dir = root / split / scene;
        size_t instances = 0;
        try {
            const Json record = read_json((root / ".ov9d" / "frames" / rel).string());
            instances = record.at("scene_gt").size();
        } catch (const std::exception& e) {
            ADD_FAILURE() << "record " << rel << " does not parse: " << e.what();
            continue;
        }
        EXPECT_GE(instances, 1u) << rel;
        const std::string rgb = (dir / "rgb" / (im + ".png")).string();
        const std::string depth = (dir / "depth" / (im + ".png")).string();
        const std::string nocs = (dir / "nocs" / (im + ".png")).string();
        expect_whole(rel, rgb, width, height, [&] { return read_rgb_image(rgb); });
        expect_whole(rel, depth, width, height, [&] { return read_depth_png(depth); });
        expect_whole(rel, nocs, width, height, [&] { return read_nocs_png(nocs); });
        for (size_t g = 0; g < instances; ++g)
            for (const char* folder : {"mask", "mask_visib"}) {
                const std::string mask =
                    (dir / folder / (im + "_" + six_digits(int(g)) + ".png")).string();
                expect_whole(rel, mask, width, height, [&] { return read_mask_png(mask); });
            }
    }
    return int(records.size());
}

KillHistory kill_and_rerun_until_done(const KillPlan& plan) {
    KillHistory h;
    std::mt19937 rng(plan.delay_seed);  // the same delays every time the test runs
    std::uniform_int_distribution<int> delay_ms(plan.min_delay_ms, plan.max_delay_ms);
    SpawnOptions logs;
    logs.out_path = plan.log_dir + "/out.txt";
    logs.err_path = plan.log_dir + "/err.txt";
    std::ostringstream log;
    for (int attempt = 0; attempt < plan.max_attempts && h.kills < plan.kill_rounds && !h.finished;
         ++attempt) {
        const int before = int(frame_records(plan.out).size());
        const int delay = delay_ms(rng);
        const pid_t pid = spawn_ov9d(plan.args, logs);
        int code = -1;
        bool exited = false;
        if (attempt > 0) {
            const auto deadline = Clock::now() + std::chrono::seconds(60);
            while (!(exited = child_exited(pid, &code)) &&
                   int(frame_records(plan.out).size()) == before && Clock::now() < deadline)
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        if (!exited) {
            std::this_thread::sleep_for(std::chrono::milliseconds(delay));
            code = kill_child(pid);
        }
        const int after = int(frame_records(plan.out).size());
        log << "attempt " << attempt << ": " << (code == 128 + SIGKILL ? "killed" : "exited")
            << " (" << code << ") after " << delay << " ms, frames done " << before << " → "
            << after << "\n";
        if (code == 128 + SIGKILL) {
            ++h.kills;
            if (after > 0 && after < plan.total_frames) ++h.mid_run_kills;
            // Whatever the moment, a frame marked done has whole images.
            expect_recorded_frames_whole(plan.out, plan.width, plan.height);
        } else if (code == 0) {
            h.finished = true;
        } else {
            log << "stderr: " << read_bytes(logs.err_path) << "\n";
            break;
        }
    }
    if (!h.finished) {
        const CliResult r = run_ov9d_argv(plan.args);
        log << "last run: exit " << r.exit_code << ": " << r.out;
        if (r.exit_code != 0) log << "stderr: " << r.err;
        h.finished = r.exit_code == 0;
    }
    h.log = log.str();
    return h;
}

}  // namespace ov9d::test
