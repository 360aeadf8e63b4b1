// The compiled part of the `trajlab` Python package (bench/python/trajlab/__init__.py
// re-exports it with the pure-Python helpers). docs/python.md describes the API.
#include <pybind11/pybind11.h>

#include "bench/python/bench_bindings.h"
#include "bench/python/planning_bindings.h"
#include "bench/python/python_stages.h"
#include "bench/python/solver_bindings.h"
#include "bench/python/trajectory_bindings.h"
#include "core/build_info.h"
#include "core/config/config_value.h"

namespace py = pybind11;

PYBIND11_MODULE(_trajlab, m) {
  m.doc() = "trajlab: corridor-constrained trajectory optimisation (docs/python.md)";
  // A config error keeps trajlab's message (file:line, allowed values); other bad input
  // arrives as ValueError (std::invalid_argument).
  py::register_exception<trajlab::ConfigError>(m, "ConfigError", PyExc_ValueError);
  m.attr("build_info") = trajlab::BuildInfoLine();
  trajlab::python::BindTrajectory(m);
  trajlab::python::BindPlanning(m);
  trajlab::python::BindSolvers(m);
  trajlab::python::BindPythonStages(m);
  trajlab::python::BindBench(m);
}
