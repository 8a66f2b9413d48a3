#include "ov9d/shard/shard_folder.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <unordered_set>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/shard/shard_sample.h"
#include "ov9d/shard/tar_shard_reader.h"
#include "ov9d/shard/tar_shard_writer.h"

namespace fs = std::filesystem;

namespace ov9d {

std::string shards_json_path(const std::string& folder) {
    return (fs::path(folder) / "shards.json").string();
}

std::string key_to_shard_path(const std::string& folder) {
    return (fs::path(folder) / "key_to_shard.json").string();
}

int count_finished_shards(const std::string& folder) {
    std::set<int> indices;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
        int index = 0;
        if (parse_shard_file_name(e.path().filename().string(), &index)) indices.insert(index);
    }
    int n = 0;
    for (int index : indices) {
        if (index != n)
            throw Error(folder, shard_file_name(index) + " exists but " + shard_file_name(n) +
                                    " does not: not a folder one run of ov9d shard wrote");
        ++n;
    }
    return n;
}

void remove_shard_temporaries(const std::string& folder) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
        if (is_tar_shard_temp_name(e.path().filename().string())) fs::remove(e.path(), ec);
}

std::vector<std::string> shard_sample_keys(const std::string& shard_path) {
    std::vector<std::string> keys;
    std::unordered_set<std::string> seen;
    std::uint64_t bytes = kTarEndBytes;
    read_tar_members(shard_path, false, [&](const TarMember& m) {
        bytes += tar_member_bytes(m.size);
        const std::string key = m.name.substr(0, m.name.find('.'));
        if (!keys.empty() && keys.back() == key) return;
        if (!seen.insert(key).second)
            throw Error(shard_path, "the members of " + key + " are not adjacent");
        keys.push_back(key);
    });
    // libarchive reads a tar cut between two members as whole; a shard of ov9d's is exactly its
    // members and the end blocks, so anything else is not one to keep.
    std::error_code ec;
    const std::uint64_t size = fs::file_size(shard_path, ec);
    if (ec || size != bytes)
        throw Error(shard_path, "is " + std::to_string(size) +
                                    " bytes, its members and end "
                                    "blocks make " +
                                    std::to_string(bytes) +
                                    ": not a whole shard as ov9d writes them; remove it");
    return keys;
}

void write_key_to_shard(const std::string& folder, int shards) {
    const std::string path = key_to_shard_path(folder);
    const std::string temp = temp_path_for(path);
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << '{';
        bool first = true;
        for (int s = 0; s < shards; ++s) {
            const std::string shard = (fs::path(folder) / shard_file_name(s)).string();
            for (const std::string& key : shard_sample_keys(shard)) {
                // Keys hold no '"', '\\' or control characters (sample_key.h): no escaping.
                out << (first ? "" : ", ") << '"' << key << "\": " << s;
                first = false;
            }
        }
        out << '}';
        out.flush();
        if (!out) {
            discard_temp_file(temp);
            throw Error(path, "cannot write");
        }
    }
    commit_temp_file(temp, path);
}

}  // namespace ov9d
