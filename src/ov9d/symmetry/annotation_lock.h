// One writer at a time in an annotations folder, across processes: the review server, a second
// server, `annotate propose` and `annotate import` all take this lock around "read the file,
// decide, write it", so a review saved meanwhile is never overwritten. An advisory flock(2) on
// the folder, released with the object (or when the process dies).
#pragma once

#include <string>

namespace ov9d {

class AnnotationFolderLock {
  public:
    // Blocks until the lock is held; throws ov9d::Error naming the folder if it cannot be
    // opened.
    explicit AnnotationFolderLock(const std::string& folder);
    ~AnnotationFolderLock();
    AnnotationFolderLock(const AnnotationFolderLock&) = delete;
    AnnotationFolderLock& operator=(const AnnotationFolderLock&) = delete;

  private:
    int fd_ = -1;
};

// A name that may become <folder>/<name>.json: letters, digits, '_', '-', '.', at most 200
// characters, not starting with '.' (so no "..", no hidden files, no path separators).
bool is_annotation_name(const std::string& name);

}  // namespace ov9d
