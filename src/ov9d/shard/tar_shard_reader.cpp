#include "ov9d/shard/tar_shard_reader.h"

#include <memory>

#include <archive.h>
#include <archive_entry.h>

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

struct ArchiveReadDeleter {
    void operator()(archive* a) const { archive_read_free(a); }
};

std::string archive_error(archive* a) {
    const char* e = archive_error_string(a);
    return e ? e : "unknown libarchive error";
}

}  // namespace

void read_tar_members(const std::string& path, bool with_data,
                      const std::function<void(const TarMember&)>& visit) {
    std::unique_ptr<archive, ArchiveReadDeleter> a(archive_read_new());
    if (!a) throw Error(path, "out of memory opening the shard");
    // Tar only, no filters: a shard is a plain tar, and anything else should be refused
    // rather than unpacked.
    archive_read_support_format_tar(a.get());
    if (archive_read_open_filename(a.get(), path.c_str(), 1 << 16) != ARCHIVE_OK)
        throw Error(path, "cannot open as a tar archive: " + archive_error(a.get()));
    TarMember member;
    for (;;) {
        archive_entry* entry = nullptr;
        const int r = archive_read_next_header(a.get(), &entry);
        if (r == ARCHIVE_EOF) break;
        if (r != ARCHIVE_OK && r != ARCHIVE_WARN)
            throw Error(path, "damaged tar archive: " + archive_error(a.get()));
        member.name = archive_entry_pathname(entry) ? archive_entry_pathname(entry) : "";
        member.size =
            archive_entry_size_is_set(entry) ? std::uint64_t(archive_entry_size(entry)) : 0;
        member.regular_file = archive_entry_filetype(entry) == AE_IFREG;
        member.mode = int(archive_entry_perm(entry));
        member.mtime = archive_entry_mtime(entry);
        member.uid = archive_entry_uid(entry);
        member.gid = archive_entry_gid(entry);
        member.bytes.clear();
        if (with_data && member.size > 0) {
            if (member.size > (std::uint64_t(1) << 32))
                throw Error(path, member.name + ": member of " + std::to_string(member.size) +
                                      " bytes is too large to be a sample's file");
            member.bytes.resize(member.size);
            const la_ssize_t n = archive_read_data(a.get(), member.bytes.data(), member.size);
            if (n < 0 || std::uint64_t(n) != member.size)
                throw Error(path, member.name + ": truncated member (" +
                                      (n < 0 ? archive_error(a.get())
                                             : std::to_string(n) + " of " +
                                                   std::to_string(member.size) + " bytes") +
                                      ")");
        } else if (archive_read_data_skip(a.get()) != ARCHIVE_OK) {
            throw Error(path, member.name + ": truncated member: " + archive_error(a.get()));
        }
        visit(member);
    }
}

}  // namespace ov9d
