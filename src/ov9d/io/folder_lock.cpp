#include "ov9d/io/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "ov9d/core/error.h"

namespace ov9d {

FolderLock::FolderLock(const std::string& folder, Wait wait) {
    fd_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0)
        throw Error(folder,
                    std::string("cannot open the folder to lock it: ") + std::strerror(errno));
    const int operation = wait == Wait::Block ? LOCK_EX : LOCK_EX | LOCK_NB;
    while (::flock(fd_, operation) != 0) {
        if (errno == EINTR) continue;
        const int e = errno;
        ::close(fd_);
        fd_ = -1;
        if (e == EWOULDBLOCK)
            throw Error(folder, "another process is writing to it (it holds the folder's lock)");
        throw Error(folder, std::string("cannot lock: ") + std::strerror(e));
    }
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace ov9d
