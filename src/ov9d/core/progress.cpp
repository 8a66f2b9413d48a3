#include "ov9d/core/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "ov9d/core/log.h"
#include "ov9d/core/stopwatch.h"

namespace ov9d {

std::string format_duration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "?";
    long s = std::lround(seconds);
    char buf[32];
    if (s < 60)
        std::snprintf(buf, sizeof buf, "%lds", s);
    else if (s < 3600)
        std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
    return buf;
}

std::string Progress::format(const std::string& label, std::size_t done, std::size_t total,
                             const std::string& unit, double elapsed_s) {
    double rate = elapsed_s > 0 ? done / elapsed_s : 0.0;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: %zu/%zu %s, %.2f %s/s", label.c_str(), done, total,
                  unit.c_str(), rate, unit.c_str());
    std::string line = buf;
    if (done < total)
        line += ", ETA " + (rate > 0 ? format_duration((total - done) / rate) : std::string("?"));
    else
        line += ", took " + format_duration(elapsed_s);
    return line;
}

Progress::Progress(std::string label, std::size_t total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_),
      tty_(isatty(STDERR_FILENO)) {}

Progress::~Progress() {
    finish();
}

void Progress::advance(std::size_t n) {
    done_ += n;
    auto now = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    double since = std::chrono::duration<double>(now - last_print_).count();
    if (since >= (tty_ ? 0.2 : 5.0)) {
        last_print_ = now;
        print(false);
    }
}

void Progress::finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;
    finished_ = true;
    print(true);
}

void Progress::print(bool final_line) {
    double elapsed = seconds_since(start_);
    std::string line = format(label_, done_.load(), total_, unit_, elapsed);
    if (tty_) {
        std::fprintf(stderr, "\r%s\033[K%s", line.c_str(), final_line ? "\n" : "");
        std::fflush(stderr);
    } else {
        log_line(line);
    }
}

}  // namespace ov9d
