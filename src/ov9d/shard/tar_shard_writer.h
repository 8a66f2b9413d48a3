// One tar shard, written with libarchive so that the same members give the same bytes: ustar
// headers, every member a regular file with mode 0444, uid and gid 0, no user or group name,
// mtime 0, and no padding past the two end-of-archive blocks.
//
// Crash safety: members go to a hidden temporary beside the target (".<name>.tmp.<pid>");
// finish() closes the archive, fsyncs it and renames it onto the target, so a file of the
// target's name is always a whole shard. A writer destroyed before finish() (an exception, a
// failed write) removes its temporary; a killed process leaves only the temporary, which
// `ov9d shard` removes when it runs again (it holds the output folder's lock, so no other
// writer can own it).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

struct archive;

namespace ov9d {

// The bytes a member of `data_size` bytes takes in a ustar archive: a 512-byte header and the
// data padded to 512. A shard is the sum over its members plus kTarEndBytes.
std::uint64_t tar_member_bytes(std::uint64_t data_size);
constexpr std::uint64_t kTarEndBytes = 1024;
// ustar's limit on a member name without a '/' prefix split.
constexpr std::size_t kTarMaxNameBytes = 100;

class TarShardWriter {
  public:
    // Creates the temporary; throws ov9d::Error naming `path` if it cannot.
    explicit TarShardWriter(std::string path);
    ~TarShardWriter();
    TarShardWriter(const TarShardWriter&) = delete;
    TarShardWriter& operator=(const TarShardWriter&) = delete;

    // Appends a member; throws ov9d::Error naming the shard and the member on failure (a name
    // over kTarMaxNameBytes, a full disk).
    void add(const std::string& name, std::string_view bytes);
    // Bytes the shard will have if finished now (members so far plus the end blocks).
    std::uint64_t size() const { return bytes_ + kTarEndBytes; }
    int members() const { return members_; }
    // Completes the shard under its name. Throws ov9d::Error on failure, leaving no target.
    void finish();

  private:
    void discard() noexcept;

    std::string path_, temp_path_;
    int fd_ = -1;
    ::archive* archive_ = nullptr;
    std::uint64_t bytes_ = 0;
    int members_ = 0;
};

// The hidden temporary name TarShardWriter uses for `path` in process `pid`, and whether a file
// name in a shard folder is such a temporary (of any process).
std::string tar_shard_temp_path(const std::string& path, long pid);
bool is_tar_shard_temp_name(const std::string& file_name);

}  // namespace ov9d
