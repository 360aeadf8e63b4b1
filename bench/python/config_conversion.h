// Python values → trajlab config trees: a config is a file path or a dict holding the same
// YAML tree, so both go through trajlab's own readers (and their file:line messages).
#pragma once
#include <string>

#include <pybind11/pybind11.h>

#include "core/config/config_value.h"

namespace trajlab::python {

// A str / os.PathLike is loaded as a file (includes resolved); a dict is serialised to JSON,
// which is YAML, and parsed under the source name `dict_source`. Throws ConfigError.
ConfigValue ConfigFromPython(const pybind11::handle& config, const std::string& dict_source);

// A dict (or None: an empty section) as a config section, e.g. {"type": "ipm", "eps_abs": 1e-9}.
ConfigValue SectionFromDict(const pybind11::handle& section, const std::string& source);

// The JSON text of `value` parsed back into Python objects (dicts, lists, floats).
pybind11::object JsonToPython(const std::string& json_text);

}  // namespace trajlab::python
