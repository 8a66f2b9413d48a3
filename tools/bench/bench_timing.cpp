#include "bench_timing.h"

#include <sys/resource.h>
#include <sys/times.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace ov9d::bench {

double RunTimes::median() const {
    if (seconds.empty()) return 0.0;
    std::vector<double> s = seconds;
    std::sort(s.begin(), s.end());
    const size_t n = s.size();
    return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

double RunTimes::min() const {
    return seconds.empty() ? 0.0 : *std::min_element(seconds.begin(), seconds.end());
}

RunTimes time_repeated(const std::function<void()>& fn, double min_seconds, int min_runs,
                       bool warm_up) {
    if (warm_up) fn();
    RunTimes times;
    double total = 0.0;
    while (total < min_seconds || times.runs() < min_runs) {
        const auto t0 = Clock::now();
        fn();
        const double dt = seconds_since(t0);
        times.seconds.push_back(dt);
        total += dt;
    }
    return times;
}

double peak_rss_mib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;  // Linux reports KiB
}

double current_rss_mib() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return resident * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void print_bench_line(const std::string& name, const Fields& fields) {
    std::string line = "BENCH " + name;
    for (const auto& [key, value] : fields) line += " " + key + "=" + value;
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

std::string fmt(double v, int precision) {
    std::ostringstream s;
    s.precision(precision);
    s << v;
    return s.str();
}

void Table::print() const {
    std::vector<size_t> width(header_.size(), 0);
    auto widen = [&](const std::vector<std::string>& row) {
        for (size_t c = 0; c < row.size() && c < width.size(); ++c)
            width[c] = std::max(width[c], row[c].size());
    };
    widen(header_);
    for (const auto& row : rows_) widen(row);
    auto print_row = [&](const std::vector<std::string>& row) {
        std::string line = "|";
        for (size_t c = 0; c < width.size(); ++c) {
            const std::string cell = c < row.size() ? row[c] : "";
            line += " " + cell + std::string(width[c] - cell.size(), ' ') + " |";
        }
        std::printf("%s\n", line.c_str());
    };
    std::printf("\n");  // Markdown wants a blank line around a table
    print_row(header_);
    std::string rule = "|";
    for (size_t w : width) rule += std::string(w + 2, '-') + "|";
    std::printf("%s\n", rule.c_str());
    for (const auto& row : rows_) print_row(row);
    std::printf("\n");
    std::fflush(stdout);
}

namespace {

// All CPUs' busy and total ticks from /proc/stat's first line.
void cpu_ticks(long long* busy, long long* total) {
    std::ifstream stat("/proc/stat");
    std::string cpu;
    long long v, sum = 0, idle = 0;
    stat >> cpu;
    for (int i = 0; i < 8 && stat >> v; ++i) {  // user nice system idle iowait irq softirq steal
        sum += v;
        if (i == 3 || i == 4) idle += v;
    }
    *busy = sum - idle;
    *total = sum;
}

long long own_ticks() {
    tms t{};
    times(&t);
    return t.tms_utime + t.tms_stime + t.tms_cutime + t.tms_cstime;
}

}  // namespace

OthersLoad::OthersLoad() {
    cpu_ticks(&busy0_, &total0_);
    own0_ = own_ticks();
}

double OthersLoad::percent() const {
    long long busy, total;
    cpu_ticks(&busy, &total);
    const long long others = (busy - busy0_) - (own_ticks() - own0_);
    return total > total0_ ? std::max(0.0, 100.0 * double(others) / double(total - total0_)) : 0.0;
}

double load_average_1min() {
    double load[1] = {0.0};
    return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

}  // namespace ov9d::bench
