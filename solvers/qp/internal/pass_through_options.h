// Options of a third-party library passed through by name (Ipopt's, NLopt's, Ceres'): the map a
// config gives and the parsing of its scalar texts. Each backend's *_pass_through file checks
// the names and ranges against its library (docs/qp_backends.md).
#pragma once

#include <map>
#include <string>

namespace trajlab {

class ConfigReader;

namespace qp_internal {

// The scalar map under `key` of the reader's section (ConfigReader::ScalarMap), name → text.
std::map<std::string, std::string> ReadPassThroughOptions(ConfigReader& reader,
                                                          const std::string& key,
                                                          const std::string& description);

// The whole of `text` as a finite-or-infinite, non-NaN double / as an int; false otherwise.
bool ParseNumberText(const std::string& text, double* value);
bool ParseIntegerText(const std::string& text, int* value);

}  // namespace qp_internal
}  // namespace trajlab
