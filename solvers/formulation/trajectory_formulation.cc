#include "solvers/formulation/trajectory_formulation.h"

#include <cmath>

#include "core/stopwatch.h"

namespace trajlab {
namespace {

// Empty when `input` and `durations` are what `formulation` can work on, else why not.
std::string CheckInput(const TrajectoryFormulation& formulation, const FormulationInput& input,
                       const std::vector<double>& durations) {
  if (!input.start.allFinite() || !input.goal.allFinite()) return "start or goal is not finite";
  if (input.waypoints.cols() < 2 || !input.waypoints.allFinite()) {
    return "the waypoint polyline needs at least two finite points";
  }
  if (formulation.traits().needs_corridor && input.corridor == nullptr) {
    return formulation.name() + " needs a corridor, and none was given";
  }
  const Eigen::Index segments = formulation.SegmentPoints(input).cols() - 1;
  if (static_cast<Eigen::Index>(durations.size()) != segments) {
    return "expected " + std::to_string(segments) + " durations (one per segment), got " +
           std::to_string(durations.size());
  }
  for (std::size_t j = 0; j < durations.size(); ++j) {
    if (!std::isfinite(durations[j]) || durations[j] <= 0.0) {
      return "duration " + std::to_string(j) + " is not finite and positive";
    }
  }
  return "";
}

}  // namespace

FormulationResult TrajectoryFormulation::Optimize(const FormulationInput& input,
                                                  const std::vector<double>& durations,
                                                  const QpSolver& solver,
                                                  const QpSettings& settings) const {
  const Stopwatch watch;
  FormulationResult result;
  const std::string problem = CheckInput(*this, input, durations);
  if (!problem.empty()) {
    result.status = Status::kInvalidInput;
    result.message = name() + ": " + problem;
  } else {
    result = DoOptimize(input, durations, solver, settings);
  }
  result.total_time_s = watch.Seconds();
  return result;
}

TrajectoryVerificationReport TrajectoryFormulation::Verify(
    const PolynomialTrajectory& trajectory, const BezierTrajectory& /*control_points*/,
    const TrajectoryVerifier& verifier, const TrajectoryVerificationInput& input) const {
  return verifier.Verify(trajectory, input);
}

PolynomialOrder ReadPolynomialOrder(ConfigReader& reader, const PolynomialOrder& defaults) {
  // Documented under the section itself, not under the type, since every type has them.
  const std::string type_section = reader.schema_section();
  reader.SetSchemaSection(reader.path());
  PolynomialOrder order;
  order.degree = reader.Integer("degree", defaults.degree, 1, 40,
                                "polynomial / Bernstein degree n of every segment (paper: 7); "
                                "n ≥ 2k − 1");
  const char* default_name = defaults.derivative_order == 4   ? "snap"
                             : defaults.derivative_order == 3 ? "jerk"
                                                              : "acceleration";
  const std::string minimize =
      reader.Choice("minimize", default_name, {"snap", "jerk", "acceleration"},
                    "minimised derivative: ∫‖p⁽ᵏ⁾‖² dt with k = 4, 3, 2 (eqs. 2, 12)");
  order.derivative_order = minimize == "snap" ? 4 : minimize == "jerk" ? 3 : 2;
  reader.SetSchemaSection(type_section);
  return order;
}

}  // namespace trajlab
