#include "ov9d/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <thread>

#include "ov9d/core/error.h"

namespace ov9d {

namespace {

std::string errno_text(int err) {
    return std::strerror(err);
}

std::string thread_tag() {
#if defined(__linux__)
    // gettid is unique among the live threads of the whole system, and short.
    return std::to_string(static_cast<long>(::gettid()));
#else
    return std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
#endif
}

}  // namespace

std::string temp_path_for(const std::string& path) {
    const std::filesystem::path target(path);
    std::string name = target.filename().string();
    if (name.empty() || name == "." || name == "..") throw Error(path, "not a file path");
    const std::string ext = target.extension().string();
    const std::string suffix =
        ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." + thread_tag() + ext;
    // A long target name must not push the temporary past the file-system's name limit; the
    // pid and thread id alone keep it unique.
    constexpr size_t kNameMax = 255;
    if (1 + name.size() + suffix.size() > kNameMax)
        name.resize(kNameMax > 1 + suffix.size() ? kNameMax - 1 - suffix.size() : 0);
    return (target.parent_path() / ("." + name + suffix)).string();
}

void discard_temp_file(const std::string& temp_path) noexcept {
    ::unlink(temp_path.c_str());
}

void commit_temp_file(const std::string& temp_path, const std::string& path) {
    if (std::rename(temp_path.c_str(), path.c_str()) != 0) {
        const int err = errno;
        discard_temp_file(temp_path);
        throw Error(path, "cannot move the finished file into place: " + errno_text(err));
    }
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
    const std::string temp = temp_path_for(path);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) throw Error(path, "cannot write: " + errno_text(errno));

    const char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : EIO;
            ::close(fd);
            discard_temp_file(temp);
            throw Error(path, "cannot write: " + errno_text(err));
        }
        p += n;
        left -= size_t(n);
    }
    // close() is where NFS and full disks report deferred write errors.
    if (::close(fd) != 0) {
        const int err = errno;
        discard_temp_file(temp);
        throw Error(path, "cannot write: " + errno_text(err));
    }
    commit_temp_file(temp, path);
}

void make_folders(const std::string& path) {
    std::error_code ec;
    std::filesystem::create_directories(path, ec);
    if (ec) throw Error(path, "cannot create the folder: " + ec.message());
}

std::string read_file(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error(path, "cannot read: " + errno_text(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int err = errno;
        ::close(fd);
        throw Error(path, "cannot read: " + errno_text(err));
    }
    if (S_ISDIR(st.st_mode)) {
        ::close(fd);
        throw Error(path, "cannot read: is a folder, expected a file");
    }

    std::string bytes;
    if (S_ISREG(st.st_mode) && st.st_size > 0) bytes.reserve(size_t(st.st_size));
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int err = errno;
            ::close(fd);
            throw Error(path, "cannot read: " + errno_text(err));
        }
        if (n == 0) break;
        bytes.append(buffer, size_t(n));
    }
    ::close(fd);
    return bytes;
}

}  // namespace ov9d
