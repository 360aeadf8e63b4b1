#include "bench/python/trajectory_bindings.h"

#include <stdexcept>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "core/polynomial_trajectory.h"

namespace py = pybind11;

namespace trajlab::python {
namespace {

// p^(derivative)(t) for every t: a [len(t), dimension] array (a scalar t gives [dimension]).
py::array_t<double> Evaluate(const PolynomialTrajectory& trajectory, const py::object& times,
                             int derivative) {
  if (derivative < 0) throw std::invalid_argument("derivative must be >= 0");
  const auto t = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(times);
  if (!t || t.ndim() > 1) throw std::invalid_argument("t must be a number or a 1-D array");
  const py::ssize_t count = t.ndim() == 0 ? 1 : t.shape(0);
  const py::ssize_t dimension = trajectory.dimension();
  py::array_t<double> out({count, dimension});
  const double* in = t.data();
  double* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < count; ++i) {
      Eigen::Map<Eigen::VectorXd> row(data + i * dimension, dimension);
      trajectory.Evaluate(in[i], derivative, row);
    }
  }
  if (t.ndim() == 0) return out.reshape({dimension});
  return out;
}

}  // namespace

py::array_t<double> ControlPointsArray(const BezierTrajectory& trajectory) {
  const int segments = trajectory.num_segments();
  const int dimension = trajectory.dimension();
  const int points = trajectory.segment(0).degree() + 1;
  py::array_t<double> out({segments, dimension, points});
  auto view = out.mutable_unchecked<3>();
  for (int j = 0; j < segments; ++j) {
    const Eigen::MatrixXd& cp = trajectory.segment(j).control_points();
    if (cp.cols() != points) throw std::logic_error("control points of different degrees");
    for (int d = 0; d < dimension; ++d) {
      for (int i = 0; i < points; ++i) view(j, d, i) = cp(d, i);
    }
  }
  return out;
}

void BindTrajectory(py::module_& m) {
  py::class_<PolynomialTrajectory>(m, "Trajectory",
                                   "Piecewise polynomial trajectory (core/polynomial_trajectory.h).")
      .def("evaluate", &Evaluate, py::arg("t"), py::arg("derivative") = 0,
           "p^(derivative) at the times t (clamped to [0, total_duration]): [len(t), dimension].")
      .def("position", [](const PolynomialTrajectory& tr, const py::object& t) { return Evaluate(tr, t, 0); })
      .def("velocity", [](const PolynomialTrajectory& tr, const py::object& t) { return Evaluate(tr, t, 1); })
      .def("acceleration",
           [](const PolynomialTrajectory& tr, const py::object& t) { return Evaluate(tr, t, 2); })
      .def_property_readonly("durations", [](const PolynomialTrajectory& tr) {
        return Eigen::Map<const Eigen::VectorXd>(tr.durations().data(), tr.num_segments()).eval();
      })
      .def_property_readonly("total_duration", &PolynomialTrajectory::total_duration)
      .def_property_readonly("num_segments", &PolynomialTrajectory::num_segments)
      .def_property_readonly("dimension", &PolynomialTrajectory::dimension)
      .def("sample_times", &PolynomialTrajectory::SampleTimes, py::arg("count"));
}

}  // namespace trajlab::python
