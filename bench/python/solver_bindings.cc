#include "bench/python/solver_bindings.h"

#include <stdexcept>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bench/pipeline/stage_options.h"
#include "bench/python/config_conversion.h"
#include "core/grid_map.h"
#include "solvers/qp/qp_problem.h"
#include "solvers/qp/qp_registry.h"
#include "solvers/qp/qp_solver.h"

namespace py = pybind11;

namespace trajlab::python {
namespace {

// {"type": type, **options}: the stage's config section, read by the stage's own reader so
// that unknown keys and ranges are checked exactly as in a config file.
ConfigValue StageSection(const char* stage, const std::string& type, const py::dict& options) {
  py::dict section(options);
  section["type"] = type;
  return SectionFromDict(section, std::string("<") + stage + " options>");
}

py::dict SolveQp(const SparseMatrix& P, const Eigen::VectorXd& q, const SparseMatrix& A,
                 const Eigen::VectorXd& l, const Eigen::VectorXd& u, const std::string& backend,
                 const py::kwargs& options) {
  const ConfigValue section = StageSection("qp", backend, options);
  const QpStageConfig config = ReadQpSection(&section);
  QpProblem problem;
  problem.name = "python";
  problem.P = P;
  problem.q = q;
  problem.A = A;
  problem.l = l;
  problem.u = u;
  const std::string invalid = ValidateQpProblem(problem);
  if (!invalid.empty()) throw std::invalid_argument("solve_qp: " + invalid);
  problem.P = UpperTriangle(problem.P);
  QpSolution solution;
  {
    py::gil_scoped_release release;
    solution = CreateQpSolver(config)->Solve(problem, config.settings);
  }
  py::dict residuals;
  residuals["primal"] = solution.residuals.primal;
  residuals["dual"] = solution.residuals.dual;
  residuals["duality_gap"] = solution.residuals.gap;
  py::dict out;
  out["x"] = solution.x;
  out["y"] = solution.y;
  out["status"] = ToString(solution.status);
  out["message"] = solution.message;
  out["backend"] = solution.backend;
  out["objective"] = solution.objective;
  out["iterations"] = solution.iterations;
  out["residuals"] = residuals;
  out["solve_time_s"] = solution.solve_time_s;
  return out;
}

py::dict AllocateTime(const Eigen::MatrixXd& waypoints, double v_max, double a_max, double j_max,
                      const std::string& type, const py::kwargs& options) {
  const ConfigValue section = StageSection("timealloc", type, options);
  const TimeAllocStageConfig config = ReadTimeAllocSection(&section);
  KinematicLimits limits;
  limits.v_max = v_max;
  limits.a_max = a_max;
  limits.j_max = j_max;
  const Eigen::MatrixXd columns = waypoints.transpose();  // rows [x, y] → one column per point
  AllocationResult result;
  {
    py::gil_scoped_release release;
    result = CreateTimeAllocator(config)->Allocate(columns, limits);
  }
  if (result.status == Status::kInvalidInput) throw std::invalid_argument(result.message);
  py::dict out;
  out["status"] = ToString(result.status);
  out["message"] = result.message;
  out["durations"] = Eigen::Map<const Eigen::VectorXd>(result.durations.data(),
                                                        result.durations.size()).eval();
  out["segment_lengths"] = result.segment_lengths;
  out["total_duration"] = result.total_duration;
  return out;
}

py::dict Search(const GridMap& map, const std::pair<int, int>& start,
                const std::pair<int, int>& goal, const std::string& type,
                const py::kwargs& options) {
  const ConfigValue section = StageSection("search", type, options);
  const SearchStageConfig config = ReadSearchSection(&section);
  SearchResult result;
  {
    py::gil_scoped_release release;
    result = CreatePathSearch(config)->Search(map, {start.first, start.second},
                                              {goal.first, goal.second});
  }
  if (result.status == Status::kInvalidInput) throw std::invalid_argument(result.message);
  Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> cells(result.cells.size(), 2);
  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    cells.row(i) << result.cells[i].x, result.cells[i].y;
  }
  py::dict out;
  out["status"] = ToString(result.status);
  out["message"] = result.message;
  out["cells"] = cells;
  out["length"] = result.length;
  out["expansions"] = result.expansions;
  return out;
}

}  // namespace

void BindSolvers(py::module_& m) {
  m.def("solve_qp", &SolveQp, py::arg("P"), py::arg("q"), py::arg("A"), py::arg("l"),
        py::arg("u"), py::arg("backend") = "admm",
        "min ½xᵀPx + qᵀx s.t. l ≤ Ax ≤ u with a registered backend; keyword options are the "
        "qp section's keys (eps_abs, eps_rel, max_iter, the backend's own). P and A are "
        "scipy.sparse matrices (P in full or its upper triangle). Returns {x, y, status, "
        "message, backend, objective, iterations, residuals, solve_time_s}.");
  m.def("qp_backend_types", [] { return QpSolverRegistry().Names(); });
  m.def("allocate_time", &AllocateTime, py::arg("waypoints"), py::arg("v_max"),
        py::arg("a_max"), py::arg("j_max") = 0.0, py::arg("type") = "trapezoidal",
        "Durations of the segments between waypoint rows [x, y] with a registered time "
        "allocator; keyword options are the timealloc section's keys (factor, the type's own).");
  m.def("search", &Search, py::arg("map"), py::arg("start"), py::arg("goal"),
        py::arg("type") = "astar",
        "A path between two (x, y) cells of `map` with a registered path search; keyword "
        "options are the search section's keys (connectivity, the type's own).");
}

}  // namespace trajlab::python
