#include "solvers/formulation/min_snap_formulation.h"

#include <cmath>

namespace trajlab {

MinSnapTrajectoryFormulation::MinSnapTrajectoryFormulation(const MinSnapOptions& options)
    : options_(options) {}

FormulationTraits MinSnapTrajectoryFormulation::traits() const {
  FormulationTraits t;
  t.needs_corridor = false;
  t.has_inequality_rows = false;
  t.degree = options_.degree;
  t.derivative_order = options_.derivative_order;
  t.continuity_order = 2 * options_.derivative_order - 2;  // eq. 3
  t.boundary_order = options_.derivative_order - 1;
  return t;
}

Eigen::Matrix2Xd MinSnapTrajectoryFormulation::SegmentPoints(const FormulationInput& input) const {
  return input.waypoints;  // eq. 4: the segments join the waypoints themselves
}

MinSnapInput MinSnapTrajectoryFormulation::MakeInput(const FormulationInput& input,
                                                     const std::vector<double>& durations) const {
  MinSnapInput m;
  m.waypoints = input.waypoints;
  m.durations = Eigen::Map<const Eigen::VectorXd>(durations.data(),
                                                  static_cast<Eigen::Index>(durations.size()));
  m.options = options_;
  return m;
}

Status MinSnapTrajectoryFormulation::BuildQp(const FormulationInput& input,
                                             const std::vector<double>& durations,
                                             QpProblem* problem, std::string* message) const {
  return BuildMinSnapQp(MakeInput(input, durations), problem, message);
}

void MinSnapTrajectoryFormulation::PrepareVerification(const FormulationInput& /*input*/,
                                                       TrajectoryVerificationInput* /*verification*/,
                                                       VerificationTolerances* tolerances) const {
  // Measured, not judged: min_snap promises neither limits nor clearance (§2.3), nor that
  // the robot's footprint misses the obstacles.
  tolerances->limit_relative = INFINITY;
  tolerances->min_clearance_m = -INFINITY;
  tolerances->footprint_m = INFINITY;
}

FormulationResult MinSnapTrajectoryFormulation::DoOptimize(const FormulationInput& input,
                                                           const std::vector<double>& durations,
                                                           const QpSolver& solver,
                                                           const QpSettings& settings) const {
  const MinSnapInput m = MakeInput(input, durations);
  const MinSnapSolution solution = SolveMinSnap(m, solver, settings);
  FormulationResult r;
  r.status = solution.status;
  r.message = solution.message;
  r.qp.solution = solution.qp;
  r.durations = durations;
  r.solve_time_s = solution.qp.solve_time_s;
  r.build_time_s = std::max(0.0, solution.total_time_s - solution.qp.solve_time_s);
  if (r.solved()) {
    r.qp.variables = m.num_segments() * m.dimension() * (m.options.degree + 1);
    r.qp.constraints = m.dimension() * BuildMinSnapRows(m.durations, m.options).num_rows();
  }
  if (!solution.trajectory.empty()) {
    r.trajectory = solution.trajectory;
    r.cost = solution.cost;
  }
  return r;
}

MinSnapOptions ReadMinSnapOptions(ConfigReader& reader) {
  MinSnapOptions o;
  const PolynomialOrder order = ReadPolynomialOrder(reader, {o.degree, o.derivative_order});
  o.degree = order.degree;
  o.derivative_order = order.derivative_order;
  reader.RequireValid(o);
  return o;
}

}  // namespace trajlab
