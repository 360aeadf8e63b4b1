// libFuzzer target: the benchmark suite reader (bench/runner/suite.h) from arbitrary YAML
// text, relative paths resolved in configs/suites/ (so the seeds' variants load the shipped
// configs). Bad input must be a
// ConfigError with a message; any other exception is a finding.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "bench/runner/suite.h"
#include "core/config/config_value.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const trajlab::ConfigValue root = trajlab::ParseConfigText(text, "fuzz_suite.yaml");
    const trajlab::Suite suite = trajlab::ReadSuite(root, TRAJLAB_FUZZ_SUITE_DIR);
    if (suite.repeats < 1) std::abort();
  } catch (const trajlab::ConfigError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
