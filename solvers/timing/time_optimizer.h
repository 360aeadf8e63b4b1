// Time optimisation (issue 15): how the durations a time allocator proposed become the
// durations of the final trajectory, with every hard constraint of the formulation kept. A
// TimeOptimizer calls TrajectoryFormulation::Optimize at duration vectors of its choosing and
// returns the best feasible answer it found; every answer it accepts is a solved, feasible QP,
// so a budget that runs out returns a valid (only slower) trajectory.
//
// Time limit: problem.settings.deadline (the pipeline's plan.time_limit) is checked before
// every solve after the first, and each solve gets the time remaining as its QP time limit
// (QpSolver::Solve). When it has passed, the optimiser stops: with an accepted answer it
// returns that answer with status success and time_limited set (the message says after how
// many solves); without one, status kTimeLimit and time_limited set.
//
// Types (config `timeopt: {type: ...}`, docs/time_optimization.md):
//   single       one solve at the allocated durations (a formulation's own retries, such as
//                bezier_corridor's time_scaling_retry, still apply): the default;
//   scale_retry  ×factor on every duration until the QP is feasible (the paper-faithful answer
//                to an infeasible allocation);
//   min_scale    the smallest global factor s (to a relative tolerance) with s·T feasible, by
//                bracketing and bisection in log s;
//   min_time     per-segment durations minimising ΣT_j + ρ·J(T) from min_scale's answer, by
//                multiplicative coordinate steps that are accepted only when feasible and better.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/config/config_reader.h"
#include "solvers/formulation/trajectory_formulation.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

// What one Optimize() call is allowed to spend and how it judges progress.
struct TimeOptimizationProblem {
  const TrajectoryFormulation* formulation = nullptr;
  const FormulationInput* input = nullptr;
  const QpSolver* solver = nullptr;
  QpSettings settings;            // its deadline bounds the whole Optimize() call
  std::vector<double> allocated;  // the allocator's durations, s (one per segment)
  // Whether a solved answer may be kept (e.g. the pipeline's exact verification of the
  // hodograph and corridor hulls, stricter than the QP's absolute residual tolerance on rows
  // scaled by T^r); empty = every answer with status success.
  std::function<bool(const FormulationResult&)> accept;
};

// The solves one Optimize() call made, and their time.
struct SolveLedger {
  int solves = 0;
  double build_time_s = 0.0;
  double solve_time_s = 0.0;
};

class TimeOptimizer {
 public:
  virtual ~TimeOptimizer() = default;
  virtual std::string name() const = 0;

  // The final trajectory. Its qp record counts the solves beyond the first (`tries`) and
  // time_scale = Σ final durations / Σ allocated; lengthened_segments counts the segments whose
  // final duration exceeds the allocated one. Times cover every solve.
  FormulationResult Optimize(const TimeOptimizationProblem& problem) const;

 protected:
  // Every solve goes through Solve() so that the ledger counts it.
  virtual FormulationResult DoOptimize(const TimeOptimizationProblem& problem,
                                       SolveLedger* ledger) const = 0;

  // Feasible: status success and, when the problem has one, accepted by problem.accept.
  static bool Accepted(const TimeOptimizationProblem& problem, const FormulationResult& result);
  // One solve at `durations`.
  static FormulationResult Solve(const TimeOptimizationProblem& problem,
                                 const std::vector<double>& durations, SolveLedger* ledger);
  // Whether problem.settings.deadline has passed (false without one).
  static bool OutOfTime(const TimeOptimizationProblem& problem);
  // The answer when the deadline stopped `optimizer`: `result` (its best accepted answer when
  // `accepted`, else its last solve) marked time_limited; without an accepted answer the
  // status becomes kTimeLimit. The message says how many solves ran.
  static FormulationResult TimeLimited(const TimeOptimizationProblem& problem,
                                       FormulationResult result, bool accepted,
                                       const std::string& optimizer, const SolveLedger& ledger);
};

// `durations` times s.
std::vector<double> Scaled(const std::vector<double>& durations, double s);

}  // namespace trajlab
