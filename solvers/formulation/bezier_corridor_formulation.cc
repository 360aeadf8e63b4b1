#include "solvers/formulation/bezier_corridor_formulation.h"

#include <cmath>

namespace trajlab {

BezierCorridorTrajectoryFormulation::BezierCorridorTrajectoryFormulation(
    const CorridorTrajectoryOptimizerOptions& options)
    : options_(options) {}

FormulationTraits BezierCorridorTrajectoryFormulation::traits() const {
  const BezierCorridorOptions& f = options_.formulation;
  FormulationTraits t;
  t.needs_corridor = true;
  t.has_inequality_rows = true;  // corridor (eq. 7) and limits (eq. 8)
  t.degree = f.degree;
  t.derivative_order = f.derivative_order;
  t.continuity_order = f.continuity_order;
  t.boundary_order = f.boundary_order;
  t.retries_infeasible = options_.time_scaling_retry.max_tries > 0;
  return t;
}

bool BezierCorridorTrajectoryFormulation::SplitsBoxes() const {
  return options_.max_piece_length > 0.0 && std::isfinite(options_.max_piece_length);
}

CorridorPieces BezierCorridorTrajectoryFormulation::Pieces(const FormulationInput& input) const {
  return SplitCorridor(*input.corridor, input.start, input.goal, options_.max_piece_length);
}

const Corridor& BezierCorridorTrajectoryFormulation::QpCorridor(const FormulationInput& input,
                                                                Corridor* storage) const {
  if (!SplitsBoxes()) return *input.corridor;
  *storage = Pieces(input).corridor;
  return *storage;
}

Eigen::Matrix2Xd BezierCorridorTrajectoryFormulation::SegmentPoints(
    const FormulationInput& input) const {
  return Pieces(input).points;
}

bool BezierCorridorTrajectoryFormulation::SupportsLimits(const KinematicLimits& limits,
                                                         std::string* why) const {
  if (options_.formulation.limit_jerk && !limits.has_jerk_limit()) {
    *why = "formulation.limit_jerk needs robot.j_max > 0 (it is 0: no jerk limit)";
    return false;
  }
  return true;
}

Status BezierCorridorTrajectoryFormulation::BuildQp(const FormulationInput& input,
                                                    const std::vector<double>& durations,
                                                    QpProblem* problem,
                                                    std::string* message) const {
  if (input.corridor == nullptr) {
    *message = "bezier_corridor needs a corridor";
    return Status::kInvalidInput;
  }
  Corridor storage;
  const BezierCorridorInput qp_input =
      MakeBezierCorridorInput(QpCorridor(input, &storage), input.start, input.goal, durations,
                              input.limits, options_.formulation);
  BezierCorridorFormulation formulation;
  return formulation.Build(qp_input, problem, message);
}

void BezierCorridorTrajectoryFormulation::PrepareVerification(
    const FormulationInput& input, TrajectoryVerificationInput* verification,
    VerificationTolerances* tolerances) const {
  Corridor storage;
  for (const Eigen::AlignedBox2d& box : QpCorridor(input, &storage).boxes) {
    verification->boxes.push_back(AxisAlignedBox{box.min(), box.max()});
  }
  const BezierCorridorOptions& f = options_.formulation;
  if (!(f.limit_velocity && f.limit_acceleration)) tolerances->limit_relative = INFINITY;
}

TrajectoryVerificationReport BezierCorridorTrajectoryFormulation::Verify(
    const PolynomialTrajectory& /*trajectory*/, const BezierTrajectory& control_points,
    const TrajectoryVerifier& verifier, const TrajectoryVerificationInput& input) const {
  return verifier.Verify(control_points, input);  // exact on the Bernstein hulls
}

FormulationResult BezierCorridorTrajectoryFormulation::DoOptimize(
    const FormulationInput& input, const std::vector<double>& durations,
    const QpSolver& solver, const QpSettings& settings) const {
  Corridor storage;
  const CorridorTrajectoryResult o = CorridorTrajectoryOptimizer(solver, settings, options_)
                                         .Optimize(QpCorridor(input, &storage), input.start,
                                                   input.goal, durations, input.limits);
  FormulationResult r;
  r.status = o.status;
  r.message = o.message;
  r.qp.solution = o.qp;
  r.qp.variables = o.num_variables;
  r.qp.constraints = o.num_constraints;
  r.qp.tries = o.tries;
  r.qp.time_scale = o.time_scale;
  r.qp.lengthened_segments = o.lengthened_segments;
  r.qp.infeasibility = o.infeasibility;
  r.qp.tightest = o.tightest;
  r.durations = o.durations;
  r.solve_time_s = o.solve_time_s;
  r.build_time_s = std::max(0.0, o.total_time_s - o.solve_time_s);
  if (!o.trajectory.empty()) {
    r.control_points = o.trajectory;
    r.trajectory = o.polynomial;
    r.cost = o.cost;
  }
  return r;
}

CorridorTrajectoryOptimizerOptions ReadBezierCorridorOptions(ConfigReader& r) {
  CorridorTrajectoryOptimizerOptions config;
  BezierCorridorOptions& o = config.formulation;
  const PolynomialOrder order = ReadPolynomialOrder(r, {o.degree, o.derivative_order});
  o.degree = order.degree;
  o.derivative_order = order.derivative_order;
  o.continuity_order = r.Integer("continuity", o.continuity_order, 0, 39,
                                 "derivatives 0..c equal at every joint (eq. 10; 3 = jerk)");
  o.boundary_order = r.Integer("boundary_order", o.boundary_order, 0, 39,
                               "derivatives 0..b fixed (at rest) at start and goal (eq. 9)");
  o.margin = r.Number("margin", o.margin, NumberRange::NonNegative(), "m",
                      "every box is shrunk by this on every side (eq. 7)");
  o.limit_velocity = r.Bool("limit_velocity", o.limit_velocity,
                            "velocity hodograph within v_max (eq. 8; per axis or on the norm by robot.limits)");
  o.limit_acceleration = r.Bool("limit_acceleration", o.limit_acceleration,
                                "acceleration hodograph within a_max (eq. 8; per axis or on the norm by robot.limits)");
  o.limit_jerk = r.Bool("limit_jerk", o.limit_jerk,
                        "jerk hodograph within j_max, per axis or on the norm by robot.limits (needs robot.j_max > 0)");
  o.normalize_objective =
      r.Bool("normalize_objective", o.normalize_objective,
             "divide the objective by its scale so backend tolerances mean something");
  config.tightest_count =
      r.Integer("tightest_count", config.tightest_count, 0, 1000,
                "how many tight constraints an infeasible result names");
  config.max_piece_length = r.Number(
      "max_piece_length", config.max_piece_length, NumberRange::NonNegative(), "m",
      "split each box's segment into pieces of at most this length in the same box (0 = one "
      "segment per box, the paper; docs/time_optimization.md, \"Pieces\")");
  ConfigReader retry = r.Section(
      "time_scaling_retry",
      "after an infeasible QP, lengthen the durations (all, or the implicated segments') by `factor` and solve again");
  retry.SetSchemaSection("formulation[bezier_corridor].time_scaling_retry");
  TimeScalingRetry& t = config.time_scaling_retry;
  t.factor = retry.Number("factor", t.factor, {1.0, INFINITY, true, true}, "",
                          "the durations in scope are multiplied by this on each retry");
  t.max_tries = retry.Integer("max_tries", t.max_tries, 0, 1000,
                              "retries after an infeasible QP (0 = off)");
  const std::string scope =
      retry.Choice("scope", t.scope == TimeScalingRetry::Scope::kAll ? "all" : "implicated",
                   {"all", "implicated"},
                   "which durations a retry lengthens: every one, or only those of the "
                   "segments the infeasibility evidence points at");
  t.scope = scope == "all" ? TimeScalingRetry::Scope::kAll : TimeScalingRetry::Scope::kImplicated;
  t.implicated_threshold =
      retry.Number("implicated_threshold", t.implicated_threshold, {0.0, 1.0, true, false}, "",
                   "scope implicated: a segment is lengthened when its rows carry at least "
                   "this fraction of the largest evidence (certificate multiplier, else violation)");
  t.on_primal_failure =
      retry.Bool("on_primal_failure", t.on_primal_failure,
                 "also retry when the backend failed without an infeasibility certificate "
                 "at a point violating the constraints (nlopt's SLSQP)");
  retry.Finish();
  r.RequireValid(config);
  return config;
}

}  // namespace trajlab
