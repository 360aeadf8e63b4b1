// libFuzzer target: the pipeline config (bench/pipeline/pipeline_config.h) from arbitrary YAML
// text. Bad input must be a ConfigError with a message; any other exception is a finding.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/config/config_value.h"
#include "bench/pipeline/pipeline_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const trajlab::ConfigValue root = trajlab::ParseConfigText(text, "fuzz.yaml");
    const trajlab::PipelineConfig config = trajlab::ReadPipelineConfig(root);
    if (!(config.robot.radius >= 0.0)) std::abort();
  } catch (const trajlab::ConfigError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
