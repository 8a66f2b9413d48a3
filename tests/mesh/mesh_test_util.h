// Helpers for the mesh tests: scratch folders, small files, captured warnings, a reference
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

#include "ov9d/core/log.h"

namespace ov9d::test {

inline std::string mesh_data(const std::string& name) {
    return std::string(OV9D_TEST_DATA) + "/meshes/" + name;
}

// A fresh folder under the system's temporary folder, removed with everything in it.
class TempDir {
  public:
    TempDir() {
        static std::atomic<int> counter{0};
        const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
        path_ = std::filesystem::temp_directory_path() /
                ("ov9d_mesh_test_" + std::to_string(::getpid()) + "_" + std::to_string(now) + "_" +
                 std::to_string(counter++));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

    // Writes `text` to `name` (creating folders on the way) and returns the full path.
    std::string write(const std::string& name, const std::string& text) const {
        const std::filesystem::path p = path_ / name;
        std::filesystem::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }

  private:
    std::filesystem::path path_;
};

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
