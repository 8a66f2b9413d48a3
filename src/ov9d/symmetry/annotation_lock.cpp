#include "ov9d/symmetry/annotation_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

#include "ov9d/core/error.h"

namespace ov9d {

AnnotationFolderLock::AnnotationFolderLock(const std::string& folder) {
    // The folder itself is locked (flock works on a directory's descriptor): no lock file to
    // leave behind in a folder people commit.
    const std::string& path = folder;
    fd_ = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0)
        throw Error(path,
                    std::string("cannot open the folder to lock it: ") + std::strerror(errno));
    while (::flock(fd_, LOCK_EX) != 0) {
        if (errno == EINTR) continue;
        const int e = errno;
        ::close(fd_);
        throw Error(path, std::string("cannot lock: ") + std::strerror(e));
    }
}

AnnotationFolderLock::~AnnotationFolderLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

bool is_annotation_name(const std::string& name) {
    if (name.empty() || name.size() > 200 || name[0] == '.') return false;
    return std::all_of(name.begin(), name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-' || c == '.';
    });
}

}  // namespace ov9d
