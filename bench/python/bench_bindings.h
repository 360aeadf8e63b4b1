// trajlab.bench: a suite sweep (bench/runner/) writing DIR/runs.jsonl, as `trajlab bench`.
#pragma once
#include <pybind11/pybind11.h>

namespace trajlab::python {

void BindBench(pybind11::module_& m);

}  // namespace trajlab::python
