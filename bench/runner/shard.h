// `--shard K/N`: a deterministic 1/N of a suite's runs, chosen by a hash of the run id, so
// that a run never changes shard when runs are added to or removed from the suite and the
// shards stay balanced as it grows (docs/cluster.md).
#pragma once

#include <string>

namespace trajlab {

struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N; 1/1 is the whole suite

  bool whole() const { return count == 1; }
  std::string ToString() const;  // "K/N"
  bool operator==(const ShardSpec& other) const {
    return index == other.index && count == other.count;
  }
};

inline constexpr int kMaxShards = 100000;

// Parses "K/N" with 1 <= K <= N <= kMaxShards. False with a message naming the text.
bool ParseShard(const std::string& text, ShardSpec* shard, std::string* message);

// The shard (1-based) of `run_id` among `count`: FNV-1a of the id modulo `count`, the same
// on every machine and compiler.
int ShardOfRun(const std::string& run_id, int count);

inline bool InShard(const std::string& run_id, const ShardSpec& shard) {
  return ShardOfRun(run_id, shard.count) == shard.index;
}

}  // namespace trajlab
