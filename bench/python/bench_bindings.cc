#include "bench/python/bench_bindings.h"

#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bench/python/config_conversion.h"
#include "bench/runner/sweep_runner.h"
#include "core/config/config_value.h"

namespace py = pybind11;

namespace trajlab::python {
namespace {

py::dict Bench(const py::object& suite_source, const std::string& out, int jobs, bool resume,
               const std::string& filter, bool progress) {
  // A dict's relative map and config paths start in the working directory.
  const bool is_dict = py::isinstance<py::dict>(suite_source);
  const ConfigValue root = ConfigFromPython(suite_source, "<suite dict>");
  const std::string base_dir =
      is_dict ? std::filesystem::current_path().string()
              : std::filesystem::path(py::str(suite_source).cast<std::string>()).parent_path().string();
  const Suite suite = ReadSuite(root, base_dir);
  SweepOptions options;
  options.out_dir = out;
  options.jobs = jobs;
  options.resume = resume;
  options.filter = filter;
  options.show_progress = progress;
  SweepResult result;
  {
    // The runs may call Python stages, which take the GIL back run by run.
    py::gil_scoped_release release;
    result = RunSweep(suite, options, std::cerr);
  }
  if (result.status != Status::kSuccess) throw std::invalid_argument("bench: " + result.message);
  py::dict summary;
  summary["runs_path"] = result.runs_path;
  summary["total"] = result.total;
  summary["ran"] = result.ran;
  summary["succeeded"] = result.succeeded;
  summary["already_recorded"] = result.already_recorded;
  summary["filtered_out"] = result.filtered_out;
  summary["write_errors"] = result.write_errors;
  summary["wall_time_s"] = result.wall_time_s;
  return summary;
}

}  // namespace

void BindBench(py::module_& m) {
  m.def("bench", &Bench, py::arg("suite"), py::arg("out"), py::arg("jobs") = 1,
        py::arg("resume") = false, py::arg("filter") = "", py::arg("progress") = false,
        "Run a suite (a file path or a dict) into out/runs.jsonl like `trajlab bench`; "
        "returns the counts. Read the rows with trajlab.read_runs(out).");
}

}  // namespace trajlab::python
