// The machine a benchmark ran on, recorded with every row (docs/benchmarks.md), next to
// core/build_info's description of the binary.
#pragma once

#include <string>

namespace trajlab {

struct MachineInfo {
  std::string cpu_model;     // /proc/cpuinfo "model name" (first CPU), "unknown" elsewhere
  std::string hostname;      // gethostname(), "unknown" when it fails
  int hardware_threads = 0;  // std::thread::hardware_concurrency(), 0 when unknown
};

// Read once, then cached (thread-safe).
const MachineInfo& GetMachineInfo();

// The current time in UTC as ISO 8601 with seconds: "2026-12-12T20:15:03Z".
std::string UtcTimestamp();

}  // namespace trajlab
