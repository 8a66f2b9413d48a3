// Helpers for the mesh tests: test meshes, captured warnings, a reference
// diameter.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#include <Eigen/Core>

#include "common/temp_dir.h"
#include "ov9d/core/log.h"

namespace ov9d::test {

inline std::string mesh_data(const std::string& name) {
    return std::string(OV9D_TEST_DATA) + "/meshes/" + name;
}

// Collects log lines for its lifetime instead of printing them.
class LogCapture {
  public:
    LogCapture() {
        previous_ = set_log_sink([this](const std::string& line) { lines.push_back(line); });
    }
    ~LogCapture() { set_log_sink(previous_); }

    bool contains(const std::string& text) const {
        for (const std::string& line : lines)
            if (line.find(text) != std::string::npos) return true;
        return false;
    }
    std::string joined() const {
        std::string all;
        for (const std::string& line : lines) all += line + "\n";
        return all;
    }

    std::vector<std::string> lines;

  private:
    LogSink previous_;
};

inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline double brute_force_diameter(const std::vector<Eigen::Vector3f>& points) {
    std::vector<double> xyz;
    xyz.reserve(3 * points.size());
    for (const Eigen::Vector3f& p : points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    double best = 0;
    for (std::size_t i = 0; i < xyz.size(); i += 3)
        for (std::size_t j = i + 3; j < xyz.size(); j += 3) {
            const double dx = xyz[i] - xyz[j], dy = xyz[i + 1] - xyz[j + 1],
                         dz = xyz[i + 2] - xyz[j + 2];
            best = std::max(best, dx * dx + dy * dy + dz * dz);
        }
    return std::sqrt(best);
}
}  // namespace ov9d::test
