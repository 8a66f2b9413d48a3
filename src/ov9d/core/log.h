// Warnings and progress messages, all on stderr, all through one sink so tests can capture them.
#pragma once

#include <functional>
#include <string>

namespace ov9d {

using LogSink = std::function<void(const std::string& line)>;

// Replaces the sink (stderr by default); returns the previous one. Not thread-safe to swap
// while other threads log: set it once at start-up or in a test.
LogSink set_log_sink(LogSink sink);

// Prints `warning: <file>: <what>`.
void warn(const std::string& file, const std::string& what);

// Prints a line as it is.
void log_line(const std::string& line);

}  // namespace ov9d
