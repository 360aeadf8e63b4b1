// trajlab.GridMap, load_map, Pipeline, PreparedMap, PlanResult and Trajectory: the
// config-driven planner (bench/pipeline/) as Python objects.
#pragma once
#include <pybind11/pybind11.h>

namespace trajlab::python {

void BindPlanning(pybind11::module_& m);

}  // namespace trajlab::python
