// Timing and reporting helpers shared by the benchmarks: repeated runs with a median, peak
// memory, and the one-line machine-readable `BENCH name key=value ...` records.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "ov9d/core/stopwatch.h"

namespace ov9d::bench {

using Clock = SteadyClock;
using ov9d::seconds_since;

// Per-run wall times of one measurement.
struct RunTimes {
    std::vector<double> seconds;
    double median() const;
    double min() const;
    int runs() const { return int(seconds.size()); }
};

// Runs `fn` once to warm caches and thread pools (not timed, unless `warm_up` is false), then
// until both `min_seconds` of timed runs and `min_runs` runs are done. A median over many runs
// resists the other processes of a shared machine better than a mean.
RunTimes time_repeated(const std::function<void()>& fn, double min_seconds, int min_runs = 5,
                       bool warm_up = true);

// ru_maxrss: the process's peak resident set so far, in MiB.
double peak_rss_mib();
// The resident set right now (/proc/self/statm), in MiB.
double current_rss_mib();

// `BENCH name k1=v1 k2=v2 ...` on stdout, for run_all.sh and other scripts to grep.
using Fields = std::vector<std::pair<std::string, std::string>>;
void print_bench_line(const std::string& name, const Fields& fields);

// Number formatting for tables and BENCH lines.
std::string fmt(double v, int precision = 3);

// A fixed-width text table (Markdown pipe syntax, so results.md can include it verbatim).
class Table {
  public:
    explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
    void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    void print() const;

  private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

// The load average over the last minute: a benchmark on a machine others are using says so.
double load_average_1min();

// How much of the machine other processes used while a measurement ran: all CPUs' busy time
// (/proc/stat) minus this process's and its waited-for children's (times(2)), as a percentage
// of all CPUs over the interval. On a shared 2-core machine this tells a clean number from one
// a colleague's compile halved.
class OthersLoad {
  public:
    OthersLoad();  // starts the interval
    double percent() const;

  private:
    long long busy0_ = 0, total0_ = 0, own0_ = 0;
};

}  // namespace ov9d::bench
