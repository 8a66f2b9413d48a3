// Consecutive shards in one folder: samples are appended in order, and a shard is finished and
// the next begun when the current one holds max_count samples or the next sample would take
// it past max_bytes. Boundaries depend only on the samples, so a resumed run that starts a
// fresh shard after the finished ones cuts where an uninterrupted run would have.
#pragma once

#include <cstdint>
#include <future>
#include <memory>
#include <string>

#include "ov9d/shard/shard_sample.h"
#include "ov9d/shard/tar_shard_writer.h"

namespace ov9d {

class ShardSequence {
  public:
    // The first shard written is shard-<first_index>.tar in `folder`; max_bytes 0 = no limit.
    ShardSequence(std::string folder, int first_index, int max_count, std::uint64_t max_bytes);

    ~ShardSequence();  // waits for a shard still being finished (its error is lost)

    // Throws ov9d::Error naming the sample when it alone exceeds max_bytes, or the error of
    // finishing the previous shard.
    void write(const ShardSample& sample);
    // Finishes the shard being written, if any, and waits until every shard is on disk under
    // its name; throws ov9d::Error if one could not be.
    void finish();

    int shards() const { return next_index_; }  // finished shards, counting earlier ones
    long long written() const { return written_; }
    std::uint64_t bytes() const { return bytes_; }  // of the shards finished here

  private:
    // Closing, fsync and rename of a full shard run on another thread while the next one fills;
    // at most one at a time, and its outcome is collected before the next starts.
    void finish_in_background();
    void wait_for_background();

    std::string folder_;
    int next_index_;
    int max_count_;
    std::uint64_t max_bytes_;
    std::unique_ptr<TarShardWriter> writer_;
    std::future<void> finishing_;
    int count_ = 0;
    long long written_ = 0;
    std::uint64_t bytes_ = 0;
};

}  // namespace ov9d
