// One writer at a time in an annotations folder, across processes: the review server, a second
// server, `annotate propose` and `annotate import` all take this lock around "read the file,
// decide, write it", so a review saved meanwhile is never overwritten.
#pragma once

#include <string>

#include "ov9d/io/folder_lock.h"

namespace ov9d {

using AnnotationFolderLock = FolderLock;  // blocking

// A name that may become <folder>/<name>.json: letters, digits, '_', '-', '.', at most 200
// characters, not starting with '.' (so no "..", no hidden files, no path separators).
bool is_annotation_name(const std::string& name);

}  // namespace ov9d
