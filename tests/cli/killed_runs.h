// What a run killed with SIGKILL leaves behind, and the kill-and-rerun loop the generators'
// resume tests share: a generator is resumable when a frame marked done always has whole images,
// no temporary outlives a finished run, and the rerun ends with the bytes of an uninterrupted run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ov9d::test {

// Files named like the writer's temporaries: a leading '.' and ".tmp." in the name.
std::vector<std::string> temporaries(const std::filesystem::path& root);

// Frame records: <root>/.ov9d/frames/<split>/<scene>/<im_id>.json, relative to frames/. Safe to
// call while ov9d writes there.
std::vector<std::filesystem::path> frame_records(const std::filesystem::path& root);

// For every frame record: the frame's images (PNG RGB, depth, NOCS, both masks of every
// instance) exist and decode whole at width × height. Failures are gtest failures naming the
// frame. Returns the number of records.
int expect_recorded_frames_whole(const std::filesystem::path& root, int width, int height);

struct KillPlan {
    std::vector<std::string> args;  // the ov9d command that writes `out`, the same every time
    std::filesystem::path out;
    int total_frames = 0;
    int width = 0, height = 0;  // of the images, for expect_recorded_frames_whole
    std::string log_dir;        // the children's stdout and stderr go here
    std::uint32_t delay_seed = 0;
    int kill_rounds = 4, max_attempts = 12;
    int min_delay_ms = 50, max_delay_ms = 600;
};

struct KillHistory {
    int kills = 0;
    int mid_run_kills = 0;  // kills that left some frames done and some not
    bool finished = false;  // the last run exited 0
    std::string log;        // one line per attempt
};

// Runs `plan.args`, SIGKILLs it after a seeded random delay (the first round from the start, the
// later ones from that attempt's first new frame, so that kills land amid frames rather than in
// the start-up), checks the frames marked done after each kill, and repeats; then runs the
// command once more to the end if no attempt finished on its own.
KillHistory kill_and_rerun_until_done(const KillPlan& plan);

}  // namespace ov9d::test
