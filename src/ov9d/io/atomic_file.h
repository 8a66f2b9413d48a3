// Writes that leave only whole files: write a temporary beside the target, then rename.
#pragma once

#include <string>
#include <string_view>

namespace ov9d {

// Writes `bytes` to `path` atomically; creates no directories. Throws ov9d::Error (with the path)
// on any failure, leaving neither the temporary nor a partial target behind.
void write_file_atomic(const std::string& path, std::string_view bytes);

// A temporary path in the same folder as `path`, unique to this process and thread, for writers
// (image libraries) that need a file name; commit_temp_file renames it onto `path`.
// The temporary keeps the target's extension (`.000000.png.tmp.<pid>.<tid>.png`) because such
// writers choose the format by it; the leading dot keeps it out of directory scans.
std::string temp_path_for(const std::string& path);
// Renames `temp_path` onto `path`; on failure removes the temporary and throws ov9d::Error.
void commit_temp_file(const std::string& temp_path, const std::string& path);
// Removes a temporary after a failed write; never throws.
void discard_temp_file(const std::string& temp_path) noexcept;

// Creates `path` and its missing parents (no-op when it exists); throws ov9d::Error naming it.
void make_folders(const std::string& path);

// Reads a whole file; throws ov9d::Error if it cannot.
std::string read_file(const std::string& path);

}  // namespace ov9d
