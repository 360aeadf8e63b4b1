// libFuzzer target: the ROS map_server YAML reader (core/map_io/ros_map.h) on arbitrary text.
// A success must satisfy every documented bound (map_limits.h).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/map_io/map_limits.h"
#include "core/map_io/ros_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const trajlab::ReadResult<trajlab::RosMapYaml> yaml =
      trajlab::ParseRosMapYaml(text, "/nonexistent/fuzz.yaml");
  if (!yaml.ok()) {
    if (yaml.message.empty()) std::abort();
    return 0;
  }
  const trajlab::RosMapYaml& y = yaml.value;
  if (!(y.resolution >= trajlab::kMinMapResolution && y.resolution <= trajlab::kMaxMapResolution))
    std::abort();
  if (!y.origin.allFinite() || y.origin.cwiseAbs().maxCoeff() > trajlab::kMaxMapOriginMagnitude)
    std::abort();
  if (!(y.free_thresh >= 0.0 && y.free_thresh < y.occupied_thresh && y.occupied_thresh <= 1.0))
    std::abort();
  return 0;
}
