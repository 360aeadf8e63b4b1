// trajlab.Trajectory: a piecewise polynomial trajectory evaluated at NumPy times.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "core/bezier_trajectory.h"

namespace trajlab::python {

void BindTrajectory(pybind11::module_& m);

// [segment, dimension, index] array of the segments' control points (all of one degree).
pybind11::array_t<double> ControlPointsArray(const BezierTrajectory& trajectory);

}  // namespace trajlab::python
