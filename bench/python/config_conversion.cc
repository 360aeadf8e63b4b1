#include "bench/python/config_conversion.h"

#include <stdexcept>

namespace py = pybind11;

namespace trajlab::python {
namespace {

std::string DictToJson(const py::handle& dict) {
  // allow_nan=False: NaN is not JSON, and YAML would read "NaN" as a string.
  return py::module_::import("json")
      .attr("dumps")(dict, py::arg("allow_nan") = false)
      .cast<std::string>();
}

}  // namespace

ConfigValue ConfigFromPython(const py::handle& config, const std::string& dict_source) {
  if (py::isinstance<py::dict>(config)) return ParseConfigText(DictToJson(config), dict_source);
  const py::object path = py::module_::import("os").attr("fspath")(config);
  return LoadConfigFile(path.cast<std::string>());
}

ConfigValue SectionFromDict(const py::handle& section, const std::string& source) {
  if (section.is_none()) return ParseConfigText("{}", source);
  if (!py::isinstance<py::dict>(section)) {
    throw std::invalid_argument(source + ": expected a dict of options");
  }
  return ParseConfigText(DictToJson(section), source);
}

py::object JsonToPython(const std::string& json_text) {
  return py::module_::import("json").attr("loads")(json_text);
}

}  // namespace trajlab::python
