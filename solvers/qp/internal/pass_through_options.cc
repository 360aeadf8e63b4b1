#include "solvers/qp/internal/pass_through_options.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

#include "core/config/config_reader.h"

namespace trajlab {
namespace qp_internal {

std::map<std::string, std::string> ReadPassThroughOptions(ConfigReader& reader,
                                                          const std::string& key,
                                                          const std::string& description) {
  std::map<std::string, std::string> options;
  for (const ConfigReader::ScalarEntry& entry : reader.ScalarMap(key, description)) {
    options[entry.key] = entry.text;
  }
  return options;
}

bool ParseNumberText(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return *end == '\0' && errno == 0 && !std::isnan(*value);
}

bool ParseIntegerText(const std::string& text, int* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long parsed = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || errno != 0 || parsed < INT_MIN || parsed > INT_MAX) return false;
  *value = static_cast<int>(parsed);
  return true;
}

}  // namespace qp_internal
}  // namespace trajlab
