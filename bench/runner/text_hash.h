// FNV-1a, 64 bit, of a byte string: a hash that is the same on every machine, compiler and
// run, for what must be reproducible across a cluster (query seeds, shard choice, the suite
// fingerprint of sweep.json). Not for security.
#pragma once

#include <cstdint>
#include <string_view>

namespace trajlab {

inline std::uint64_t Fnv1a64(std::string_view bytes,
                             std::uint64_t hash = 0xcbf29ce484222325ULL) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace trajlab
