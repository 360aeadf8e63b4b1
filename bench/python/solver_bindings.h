// The stages used alone: trajlab.solve_qp (every registered QP backend on SciPy sparse /
// NumPy data), trajlab.allocate_time (every time allocator) and trajlab.search (every path
// search), each configured by the same keys as its config section.
#pragma once
#include <pybind11/pybind11.h>

namespace trajlab::python {

void BindSolvers(pybind11::module_& m);

}  // namespace trajlab::python
