// Progress of a long run on stderr: done/total, rate and ETA. On a terminal it redraws one line;
// elsewhere (CI logs) it prints a line at most every few seconds.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace ov9d {

class Progress {
  public:
    // `unit` names what is counted ("objects", "frames").
    Progress(std::string label, std::size_t total, std::string unit);
    ~Progress();

    void advance(std::size_t n = 1);  // thread-safe
    void finish();                    // prints the final line once
    std::size_t done() const { return done_.load(); }

    // The line as printed, e.g. "render: 120/1000 frames, 3.2 frames/s, ETA 4m35s".
    static std::string format(const std::string& label, std::size_t done, std::size_t total,
                              const std::string& unit, double elapsed_s);

  private:
    void print(bool final_line);

    std::string label_, unit_;
    std::size_t total_;
    std::atomic<std::size_t> done_{0};
    std::chrono::steady_clock::time_point start_, last_print_;
    std::mutex mutex_;
    bool tty_ = false;
    bool finished_ = false;
};

// "4m35s", "2h03m", "12s".
std::string format_duration(double seconds);

}  // namespace ov9d
