#include "bench/runner/shard.h"

#include <cerrno>
#include <cstdlib>

#include "bench/runner/text_hash.h"

namespace trajlab {
namespace {

// A positive decimal integer filling the whole text, else -1.
long ParsePositive(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return -1;
  errno = 0;
  const long value = std::strtol(text.c_str(), nullptr, 10);
  return errno == ERANGE ? -1 : value;
}

}  // namespace

std::string ShardSpec::ToString() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

bool ParseShard(const std::string& text, ShardSpec* shard, std::string* message) {
  const std::size_t slash = text.find('/');
  const long k = slash == std::string::npos ? -1 : ParsePositive(text.substr(0, slash));
  const long n = slash == std::string::npos ? -1 : ParsePositive(text.substr(slash + 1));
  if (k < 1 || n < 1 || k > n || n > kMaxShards) {
    *message = "--shard '" + text + "': expected K/N with integers 1 <= K <= N <= " +
               std::to_string(kMaxShards) + " (e.g. 2/8)";
    return false;
  }
  shard->index = static_cast<int>(k);
  shard->count = static_cast<int>(n);
  return true;
}

int ShardOfRun(const std::string& run_id, int count) {
  return static_cast<int>(Fnv1a64(run_id) % static_cast<std::uint64_t>(count)) + 1;
}

}  // namespace trajlab
