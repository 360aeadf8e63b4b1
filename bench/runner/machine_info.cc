#include "bench/runner/machine_info.h"

#include <unistd.h>

#include <ctime>
#include <fstream>
#include <thread>

namespace trajlab {
namespace {

std::string Trim(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  const std::size_t last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

std::string ReadCpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos && Trim(line.substr(0, colon)) == "model name") {
      const std::string model = Trim(line.substr(colon + 1));
      if (!model.empty()) return model;
    }
  }
  return "unknown";
}

std::string ReadHostname() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

}  // namespace

const MachineInfo& GetMachineInfo() {
  static const MachineInfo info{ReadCpuModel(), ReadHostname(),
                                static_cast<int>(std::thread::hardware_concurrency())};
  return info;
}

std::string UtcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace trajlab
