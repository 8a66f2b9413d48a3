// ov9d::Error: bad input, named by the file it came from.
#pragma once

#include <stdexcept>
#include <string>

namespace ov9d {

// Raised for anything wrong with what the user gave us (a malformed mesh, broken JSON, a NaN
// pose, a missing path). The CLI prints it as one line, `error: <file>: <what>`.
class Error : public std::runtime_error {
  public:
    Error(std::string file, std::string what)
        : std::runtime_error(file.empty() ? what : file + ": " + what),
          file_(std::move(file)),
          what_(std::move(what)) {}

    const std::string& file() const { return file_; }
    const std::string& reason() const { return what_; }

  private:
    std::string file_;
    std::string what_;
};

}  // namespace ov9d
