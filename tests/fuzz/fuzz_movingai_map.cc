// libFuzzer target: the MovingAI .map reader (core/map_io/movingai_map.h) on arbitrary text,
// with a cell limit of 10⁶ so that one input cannot ask for much memory. A success is a map
// of at most that many cells, resolution 1, origin (0, 0).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/map_io/movingai_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const trajlab::ReadResult<trajlab::GridMap> map =
      trajlab::ParseMovingAiMap(text, "fuzz.map", 1000000);
  if (!map.ok()) {
    if (map.message.empty()) std::abort();
    return 0;
  }
  const trajlab::GridMap& m = map.value;
  if (m.size() > 1000000u || m.resolution() != 1.0 || !m.origin().isZero()) std::abort();
  if (m.Count(trajlab::Occupancy::kUnknown) != 0) std::abort();  // .map cells are never unknown
  return 0;
}
