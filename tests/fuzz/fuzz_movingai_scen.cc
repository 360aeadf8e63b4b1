// libFuzzer target: the MovingAI .scen reader (core/map_io/movingai_map.h) on arbitrary text.
// Every scenario of a success lies inside its declared map size.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/map_io/movingai_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto scenarios = trajlab::ParseMovingAiScenarios(text, "fuzz.scen");
  if (!scenarios.ok()) {
    if (scenarios.message.empty()) std::abort();
    return 0;
  }
  for (const trajlab::MovingAiScenario& s : scenarios.value) {
    if (s.start.x < 0 || s.start.y < 0 || s.goal.x < 0 || s.goal.y < 0) std::abort();
    if (s.start.x >= s.map_width || s.goal.x >= s.map_width) std::abort();
    if (s.start.y >= s.map_height || s.goal.y >= s.map_height) std::abort();
    if (!std::isfinite(s.optimal_length)) std::abort();
  }
  return 0;
}
