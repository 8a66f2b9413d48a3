// Reading a tar shard back (libarchive): for `ov9d check` on shards, and for a resumed
// `ov9d shard` to learn which samples its finished shards hold.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace ov9d {

struct TarMember {
    std::string name;
    std::uint64_t size = 0;
    bool regular_file = true;
    int mode = 0;  // permission bits
    long long mtime = 0;
    long long uid = 0, gid = 0;
    std::string bytes;  // the data, when asked for
};

// Calls `visit` for each member in archive order, with its data when `with_data`. Throws
// ov9d::Error naming the shard when it is not a tar archive or is truncated or damaged.
void read_tar_members(const std::string& path, bool with_data,
                      const std::function<void(const TarMember&)>& visit);

}  // namespace ov9d
