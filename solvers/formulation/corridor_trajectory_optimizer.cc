#include "solvers/formulation/corridor_trajectory_optimizer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/stopwatch.h"

namespace trajlab {

bool TimeScalingRetry::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(factor) || !(factor > 1.0)) return fail("time_scaling_retry.factor must be > 1");
  if (max_tries < 0) return fail("time_scaling_retry.max_tries must be >= 0 (0 = off)");
  if (!(implicated_threshold > 0.0 && implicated_threshold <= 1.0)) {
    return fail("time_scaling_retry.implicated_threshold must lie in (0, 1]");
  }
  return true;
}

bool CorridorTrajectoryOptimizerOptions::IsValid(std::string* why) const {
  std::string reason;
  if (!formulation.IsValid(&reason)) {
    if (why) *why = "formulation: " + reason;
    return false;
  }
  if (!time_scaling_retry.IsValid(why)) return false;
  if (tightest_count < 0) {
    if (why) *why = "tightest_count must be >= 0";
    return false;
  }
  if (!(max_piece_length >= 0.0)) {  // also NaN
    if (why) *why = "max_piece_length must be >= 0";
    return false;
  }
  return true;
}

namespace {

// A backend failure (not a limit, not a certificate, not an unsupported problem) at an x that
// violates the rows beyond the tolerance.
bool IsPrimalFailure(const QpProblem& problem, const QpSolution& qp, const QpSettings& settings) {
  switch (qp.status) {
    case Status::kSuccess:
    case Status::kApproximate:
    case Status::kInfeasible:
    case Status::kUnsupported:
    case Status::kInvalidInput:
    case Status::kIterationLimit:  // stopped by a limit: no evidence about feasibility
    case Status::kTimeLimit:
    case Status::kUnbounded:
    case Status::kNotAvailable:
      return false;
    default:
      break;
  }
  if (qp.x.size() != problem.num_variables() || !qp.x.allFinite()) return false;
  const Eigen::VectorXd y = Eigen::VectorXd::Zero(problem.num_constraints());
  return !ResidualsWithinTolerance(problem, qp.x, y, settings, /*check_dual=*/false);
}

// Segments whose inequality rows carry at least `threshold` of the infeasibility evidence, as
// TightestConstraints ranks it: the certificate's |y| relative to its largest entry, or, without
// duals, the violation at x relative to the largest one. Empty when there is no evidence.
std::vector<bool> ImplicatedSegments(const BezierCorridorFormulation& formulation, int segments,
                                     const QpProblem& problem, const QpSolution& qp,
                                     double threshold) {
  const std::vector<TightConstraint> tight =
      formulation.TightestConstraints(problem, qp, problem.num_constraints());
  std::vector<bool> implicated;
  if (tight.empty()) return implicated;
  const bool by_dual = tight.front().weight > 0.0;  // sorted: the first is the largest
  const double largest = by_dual ? 1.0 : tight.front().violation;
  implicated.assign(static_cast<std::size_t>(segments), false);
  for (const TightConstraint& t : tight) {
    const double share = by_dual ? t.weight : t.violation / largest;
    if (share < threshold) break;
    if (t.label.segment >= 0 && t.label.segment < segments) {
      implicated[static_cast<std::size_t>(t.label.segment)] = true;
    }
  }
  return implicated;
}

}  // namespace

CorridorTrajectoryOptimizer::CorridorTrajectoryOptimizer(
    const QpSolver& solver, const QpSettings& settings,
    const CorridorTrajectoryOptimizerOptions& options)
    : solver_(solver), settings_(settings), options_(options) {}

BezierCorridorInput MakeBezierCorridorInput(const Corridor& corridor,
                                            const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal,
                                            const std::vector<double>& durations,
                                            const KinematicLimits& limits,
                                            const BezierCorridorOptions& options) {
  BezierCorridorInput input;
  input.boxes.reserve(corridor.boxes.size());
  for (const Eigen::AlignedBox2d& box : corridor.boxes) {
    input.boxes.push_back(AxisAlignedBox{box.min(), box.max()});
  }
  input.durations = Eigen::Map<const Eigen::VectorXd>(durations.data(),
                                                      static_cast<Eigen::Index>(durations.size()));
  input.start = start;
  input.goal = goal;
  input.limits = limits;
  input.options = options;
  return input;
}

CorridorTrajectoryResult CorridorTrajectoryOptimizer::Optimize(
    const Corridor& corridor, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
    const std::vector<double>& durations, const KinematicLimits& limits) const {
  return Optimize(MakeBezierCorridorInput(corridor, start, goal, durations, limits,
                                          options_.formulation));
}

CorridorTrajectoryResult CorridorTrajectoryOptimizer::Optimize(
    const BezierCorridorInput& given) const {
  Stopwatch watch;
  CorridorTrajectoryResult result;
  auto finish = [&](Status status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.total_time_s = watch.Seconds();
    return result;
  };
  std::string why;
  if (!options_.IsValid(&why)) return finish(Status::kInvalidInput, "optimizer options: " + why);
  if (!settings_.IsValid(&why)) return finish(Status::kInvalidInput, "QP settings: " + why);

  BezierCorridorInput input = given;
  input.options = options_.formulation;
  const TimeScalingRetry& retry = options_.time_scaling_retry;
  BezierCorridorFormulation formulation;
  QpProblem problem;
  const double given_total = given.durations.sum();
  std::vector<bool> lengthened(static_cast<std::size_t>(input.durations.size()), false);
  for (int attempt = 0;; ++attempt) {
    result.tries = attempt;
    if (attempt > 0) {
      std::vector<bool> scope;
      if (retry.scope == TimeScalingRetry::Scope::kImplicated) {
        scope = ImplicatedSegments(formulation, input.num_segments(), problem, result.qp,
                                   retry.implicated_threshold);
      }
      for (Eigen::Index j = 0; j < input.durations.size(); ++j) {
        if (scope.empty() || scope[static_cast<std::size_t>(j)]) {
          input.durations[j] *= retry.factor;
          lengthened[static_cast<std::size_t>(j)] = true;
        }
      }
    }
    result.time_scale = given_total > 0.0 ? input.durations.sum() / given_total : 1.0;
    result.lengthened_segments =
        static_cast<int>(std::count(lengthened.begin(), lengthened.end(), true));
    result.durations.assign(input.durations.data(),
                            input.durations.data() + input.durations.size());

    Stopwatch build_watch;
    std::string message;
    const Status built = formulation.Build(input, &problem, &message);
    result.build_time_s += build_watch.Seconds();
    if (built == Status::kInfeasible && formulation.infeasibility_depends_on_durations()) {
      // Boundary-fixed control points outside their rows at these durations: the same
      // evidence a solver would give, handled like an infeasible solve.
      result.qp = QpSolution{};
      result.qp.status = Status::kInfeasible;
      result.qp.message = message;
    } else if (built != Status::kSuccess) {
      // Any other build failure does not depend on the durations, so no retry helps.
      return finish(built, "bezier_corridor: " + message);
    } else {
      result.num_variables = problem.num_variables();
      result.num_constraints = problem.num_constraints();
      result.objective_scale = formulation.objective_scale();
      if (problem.num_variables() == 0) {
        // Everything is fixed by the boundary states (one segment of degree 2b+1, with
        // elimination) and Build has checked every row: nothing is left to solve.
        result.qp = QpSolution{};
        result.qp.status = Status::kSuccess;
        result.qp.backend = solver_.name();
        result.qp.objective = problem.c;
        result.qp.residuals.objective = problem.c;
      } else {
        result.qp = solver_.Solve(problem, settings_);
      }
    }
    result.solve_time_s += result.qp.solve_time_s;
    if (result.qp.status == Status::kInfeasible) {
      result.infeasibility_suspected = false;
    } else if (IsPrimalFailure(problem, result.qp, settings_) && retry.on_primal_failure &&
               attempt < retry.max_tries) {
      // No certificate, but the point found violates the rows: treat it like an infeasible
      // solve for the retry, and say so.
      if (attempt == 0) result.infeasibility = "suspected: " + result.qp.message;
      result.infeasibility_suspected = true;
      continue;
    }
    if (result.qp.status == Status::kInfeasible) {
      if (attempt == 0 || attempt == retry.max_tries) {
        result.infeasibility = result.qp.message;
        // After a Build infeasibility there is no QP to rank rows of (`problem` is whatever the
        // interrupted build left); its message names the violated row.
        result.tightest =
            result.qp.backend.empty()
                ? std::vector<TightConstraint>{}
                : formulation.TightestConstraints(problem, result.qp, options_.tightest_count);
      }
      if (attempt < retry.max_tries) continue;
      std::ostringstream os;
      os << "the QP is infeasible (" << result.qp.message << ")";
      if (retry.max_tries > 0) {
        os << " after " << attempt << " time-scaling retries (durations × " << result.time_scale
           << ")";
      }
      if (!result.tightest.empty()) {
        os << "; tightest: ";
        for (std::size_t i = 0; i < result.tightest.size(); ++i) {
          os << (i ? "; " : "") << result.tightest[i].description;
        }
      }
      return finish(Status::kInfeasible, os.str());
    }
    break;
  }

  if (result.qp.x.size() == problem.num_variables()) {  // (also for 0 variables)
    if (options_.project_equalities && problem.num_variables() > 0) {
      result.projection = ProjectOntoEqualityRows(problem, &result.qp.x, &result.qp.y);
      if (result.projection.applied) {
        // The reported objective and residuals are those of the projected point.
        if (result.qp.y.size() == problem.num_constraints()) {
          result.qp.residuals = ComputeResiduals(problem, result.qp.x, result.qp.y);
        }
        result.qp.objective = problem.Objective(result.qp.x);
      }
    }
    std::string message;
    if (formulation.Recover(result.qp.x, &result.trajectory, &message) == Status::kSuccess) {
      result.polynomial = result.trajectory.ToPolynomial();
      result.cost = result.polynomial.DerivativeEnergy(options_.formulation.derivative_order);
    } else if (result.qp.status == Status::kSuccess) {
      return finish(Status::kSolverError, "bezier_corridor recovery: " + message);
    }
  }
  std::string message = result.qp.message;
  if (result.tries > 0 && result.qp.status == Status::kSuccess) {
    std::ostringstream os;
    os << "feasible after " << result.tries << " time-scaling retries (durations × "
       << result.time_scale << ")";
    if (result.infeasibility_suspected) {
      os << "; the last retry followed a failure without certificate: " << result.infeasibility;
    }
    message = os.str();
  }
  return finish(result.qp.status, message);
}

}  // namespace trajlab
