#include "ov9d/core/log.h"

#include <cstdio>
#include <mutex>

namespace ov9d {
namespace {

std::mutex& log_mutex() {
    static std::mutex m;
    return m;
}

LogSink& current_sink() {
    static LogSink sink = [](const std::string& line) {
        std::fputs(line.c_str(), stderr);
        std::fputc('\n', stderr);
    };
    return sink;
}

}  // namespace

LogSink set_log_sink(LogSink sink) {
    std::lock_guard<std::mutex> lock(log_mutex());
    LogSink previous = std::move(current_sink());
    current_sink() = std::move(sink);
    return previous;
}

void log_line(const std::string& line) {
    std::lock_guard<std::mutex> lock(log_mutex());
    current_sink()(line);
}

void warn(const std::string& file, const std::string& what) {
    log_line("warning: " + (file.empty() ? what : file + ": " + what));
}

}  // namespace ov9d
