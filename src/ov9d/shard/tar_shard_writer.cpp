#include "ov9d/shard/tar_shard_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <archive.h>
#include <archive_entry.h>

#include "ov9d/core/error.h"

namespace ov9d {

std::uint64_t tar_member_bytes(std::uint64_t data_size) {
    return 512 + (data_size + 511) / 512 * 512;
}

std::string tar_shard_temp_path(const std::string& path, long pid) {
    const std::filesystem::path p(path);
    return (p.parent_path() / ("." + p.filename().string() + ".tmp." + std::to_string(pid)))
        .string();
}

bool is_tar_shard_temp_name(const std::string& file_name) {
    return file_name.size() > 1 && file_name[0] == '.' &&
           file_name.find(".tar.tmp.") != std::string::npos;
}

TarShardWriter::TarShardWriter(std::string path)
    : path_(std::move(path)), temp_path_(tar_shard_temp_path(path_, long(::getpid()))) {
    fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw Error(path_, std::string("cannot create the shard: ") + std::strerror(errno));
    archive_ = archive_write_new();
    // 64 KiB writes, and no padding of the last block: the shard's size is then exactly its
    // members plus the end blocks, so --max-bytes can be held to the byte. (The block size
    // changes how the bytes are written, not which bytes.)
    if (!archive_ || archive_write_set_format_ustar(archive_) != ARCHIVE_OK ||
        archive_write_set_bytes_per_block(archive_, 65536) != ARCHIVE_OK ||
        archive_write_set_bytes_in_last_block(archive_, 1) != ARCHIVE_OK ||
        archive_write_open_fd(archive_, fd_) != ARCHIVE_OK) {
        const char* e = archive_ ? archive_error_string(archive_) : "out of memory";
        const std::string why = e ? e : "unknown libarchive error";
        discard();
        throw Error(path_, "cannot start the shard: " + why);
    }
}

TarShardWriter::~TarShardWriter() {
    discard();
}

void TarShardWriter::discard() noexcept {
    if (archive_) {
        archive_write_free(archive_);  // closes the archive (not the descriptor)
        archive_ = nullptr;
    }
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
        ::unlink(temp_path_.c_str());
    }
}

void TarShardWriter::add(const std::string& name, std::string_view bytes) {
    if (!archive_) throw Error(path_, "the shard is finished or failed; cannot add " + name);
    if (name.empty() || name.size() > kTarMaxNameBytes)
        throw Error(path_, "member name \"" + name + "\" is " + std::to_string(name.size()) +
                               " bytes; a ustar name holds 1 to 100");
    archive_entry* entry = archive_entry_new();
    archive_entry_set_pathname(entry, name.c_str());
    archive_entry_set_size(entry, la_int64_t(bytes.size()));
    archive_entry_set_filetype(entry, AE_IFREG);
    archive_entry_set_perm(entry, 0444);
    archive_entry_set_mtime(entry, 0, 0);
    archive_entry_set_uid(entry, 0);
    archive_entry_set_gid(entry, 0);
    const bool ok = archive_write_header(archive_, entry) == ARCHIVE_OK &&
                    (bytes.empty() || archive_write_data(archive_, bytes.data(), bytes.size()) ==
                                          la_ssize_t(bytes.size()));
    archive_entry_free(entry);
    if (!ok) {
        const std::string why =
            archive_error_string(archive_) ? archive_error_string(archive_) : "write failed";
        discard();
        throw Error(path_, "cannot write member " + name + ": " + why);
    }
    bytes_ += tar_member_bytes(bytes.size());
    ++members_;
}

void TarShardWriter::finish() {
    if (!archive_) throw Error(path_, "the shard is finished or failed");
    if (archive_write_close(archive_) != ARCHIVE_OK) {
        const char* e = archive_error_string(archive_);
        const std::string why = e ? e : "write failed";
        discard();
        throw Error(path_, "cannot finish the shard: " + why);
    }
    archive_write_free(archive_);
    archive_ = nullptr;
    const bool synced = ::fsync(fd_) == 0;
    const int sync_errno = errno;
    const bool closed = ::close(fd_) == 0;
    fd_ = -1;
    if (!synced || !closed) {
        ::unlink(temp_path_.c_str());
        throw Error(path_, std::string("cannot flush the shard: ") +
                               std::strerror(synced ? errno : sync_errno));
    }
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(temp_path_.c_str());
        throw Error(path_, "cannot rename the finished shard into place: " + why);
    }
}

}  // namespace ov9d
