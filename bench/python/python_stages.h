// Stages written in Python: a class registered under a name in TimeAllocatorRegistry() or
// PathSearchRegistry() and then used by configs, Pipeline.plan and trajlab.bench like a
// built-in type (docs/python.md).
//
// The class may declare `options = {key: default}` (floats, ints or bools): those keys are read
// from the config section through the ConfigReader (so they are checked, documented and
// unknown ones refused like a C++ type's) and passed to the constructor as keywords.
//   time allocator: allocate(waypoints [N, D], segment_lengths [N-1], limits dict) → durations
//   path search:    search(occupancy [y, x] uint8 view, start (x, y), goal (x, y))
//                   → a sequence of (x, y) cells from start to goal, or None for no path
//
// The GIL: the C++ stage acquires it for the constructor and every call, so Python stages
// run one at a time whatever the number of worker threads (trajlab.bench jobs > 1 serialises
// on them; the C++ stages of the other runs still run in parallel).
#pragma once
#include <string>

#include <pybind11/pybind11.h>

namespace trajlab::python {

void BindPythonStages(pybind11::module_& m);

}  // namespace trajlab::python
