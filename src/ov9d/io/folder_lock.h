// One writer at a time in a folder, across processes: an advisory flock(2) on the folder's own
// descriptor (no lock file left in folders people commit or ship), released with the object or
// when the process dies, so a killed run never leaves a stale lock.
#pragma once

#include <string>

namespace ov9d {

class FolderLock {
  public:
    enum class Wait { Block, Fail };
    // Block: waits until the lock is held. Fail: throws ov9d::Error naming the folder at once
    // when another process holds it ("another process is writing to it"). Throws ov9d::Error
    // naming the folder when it cannot be opened.
    explicit FolderLock(const std::string& folder, Wait wait = Wait::Block);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

  private:
    int fd_ = -1;
};

}  // namespace ov9d
