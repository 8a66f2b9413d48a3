#include "ov9d/shard/shard_sequence.h"

#include <filesystem>

#include "ov9d/core/error.h"

namespace ov9d {

ShardSequence::ShardSequence(std::string folder, int first_index, int max_count,
                             std::uint64_t max_bytes)
    : folder_(std::move(folder)),
      next_index_(first_index),
      max_count_(max_count),
      max_bytes_(max_bytes) {}

void ShardSequence::write(const ShardSample& sample) {
    const std::uint64_t bytes = sample.tar_bytes();
    if (max_bytes_ && bytes + kTarEndBytes > max_bytes_)
        throw Error(sample.key, "sample takes " + std::to_string(bytes + kTarEndBytes) +
                                    " bytes in a shard, more than --max-bytes " +
                                    std::to_string(max_bytes_));
    if (writer_ && (count_ >= max_count_ || (max_bytes_ && writer_->size() + bytes > max_bytes_)))
        finish_in_background();
    if (!writer_) {
        writer_ = std::make_unique<TarShardWriter>(
            (std::filesystem::path(folder_) / shard_file_name(next_index_)).string());
        count_ = 0;
    }
    for (const ShardMember& m : sample.members) writer_->add(sample.key + "." + m.suffix, m.bytes);
    ++count_;
    ++written_;
}

ShardSequence::~ShardSequence() {
    if (finishing_.valid()) finishing_.wait();
}

void ShardSequence::wait_for_background() {
    if (finishing_.valid()) finishing_.get();  // rethrows its ov9d::Error
}

void ShardSequence::finish_in_background() {
    wait_for_background();
    bytes_ += writer_->size();
    finishing_ = std::async(
        std::launch::async,
        [writer = std::shared_ptr<TarShardWriter>(std::move(writer_))] { writer->finish(); });
    ++next_index_;
}

void ShardSequence::finish() {
    if (writer_) finish_in_background();
    wait_for_background();
}

}  // namespace ov9d
