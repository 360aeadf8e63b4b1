// Build → solve → recover for the `bezier_corridor` formulation, with the infeasibility report
// and the `time_scaling_retry` option (docs/bezier_corridor.md): when the QP is infeasible
// (durations too short for the limits), every duration is multiplied by `factor` and the QP
// is built and solved again, up to `max_tries` times.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/bezier_trajectory.h"
#include "core/kinematic_limits.h"
#include "core/polynomial_trajectory.h"
#include "core/status.h"
#include "core/corridor.h"
#include "solvers/formulation/bezier_corridor.h"
#include "solvers/qp/qp_problem.h"
#include "solvers/qp/equality_projection.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

struct TimeScalingRetry {
  // Which durations a retry lengthens.
  enum class Scope {
    kAll,         // every segment (the whole trajectory is slowed down uniformly)
    kImplicated,  // only the segments whose rows carry the infeasibility evidence (see below);
                  // every segment when there is no evidence to go by
  };
  double factor = 1.5;  // > 1: the durations in scope are multiplied by this on each retry
  int max_tries = 0;    // ≥ 0: retries after an infeasible QP; 0 = off
  Scope scope = Scope::kAll;
  // kImplicated: segment j is in scope when the largest weight of its inequality rows
  // (|y_i| / max |y| of the certificate, or the violation relative to the largest one when the
  // backend returns no duals) is at least this, in (0, 1].
  double implicated_threshold = 0.1;
  // Also retry when the backend stopped without a certificate at a point that violates the
  // constraints beyond the tolerance (r_p too large): what a backend that cannot prove
  // infeasibility (nlopt's SLSQP) returns on an infeasible QP.
  bool on_primal_failure = true;

  bool IsValid(std::string* why) const;
};

struct CorridorTrajectoryOptimizerOptions {
  BezierCorridorOptions formulation;
  TimeScalingRetry time_scaling_retry;
  int tightest_count = 5;  // ≥ 0: how many tight constraints an infeasible result names
  // After a solve that returned x, project it onto the equality rows (continuity and
  // boundary, eqs. 9–10; solvers/qp/equality_projection.h), so that an iterative backend's
  // row residual does not become a jump at a joint. No effect with eliminate_equalities.
  bool project_equalities = true;
  // m; > 0: the BezierCorridorTrajectoryFormulation splits box j's segment into
  // ⌈length / this⌉ pieces in the same box (solvers/formulation/corridor_pieces.h); 0 = one
  // segment per box, as in the paper.
  double max_piece_length = 0.0;

  bool IsValid(std::string* why) const;
};

struct CorridorTrajectoryResult {
  Status status = Status::kSolverError;
  std::string message;              // why, when status is not kSuccess
  BezierTrajectory trajectory;      // set whenever the last QP returned a solution vector
  PolynomialTrajectory polynomial;  // the same in the τ-monomial basis (eq. 6)
  double cost = 0.0;                // Σ_j ∫‖p^(k)‖² dt of the trajectory (exact)
  QpSolution qp;                    // the last solve's answer (x and residuals after the
                                    // projection)
  EqualityProjection projection;    // what project_equalities did to the last x
  double objective_scale = 1.0;     // of the last QP: cost = qp.objective × this
  int num_variables = 0;            // of the last QP
  int num_constraints = 0;
  int tries = 0;                    // retries with lengthened durations that were made
                                    // (0: the first solve gave the final answer)
  double time_scale = 1.0;          // Σ durations used / Σ durations given (factor^tries
                                    // with scope kAll)
  int lengthened_segments = 0;      // segments lengthened at least once by the retries
  std::vector<double> durations;    // s, the durations of the last QP
  // Of the FIRST infeasible solve (the one a retry reacts to), when there was one: its
  // message and the constraints its evidence points at (BezierCorridorFormulation::
  // TightestConstraints); on a final infeasible status they describe the last solve.
  std::string infeasibility;
  bool infeasibility_suspected = false;  // the last retry followed a primal failure, not a
                                         // certificate (TimeScalingRetry::on_primal_failure)
  std::vector<TightConstraint> tightest;
  double build_time_s = 0.0;        // all builds
  double solve_time_s = 0.0;        // all solves
  double total_time_s = 0.0;        // the whole Optimize() call
};

class CorridorTrajectoryOptimizer {
 public:
  // `solver` must outlive the optimizer.
  CorridorTrajectoryOptimizer(const QpSolver& solver, const QpSettings& settings = QpSettings{},
                              const CorridorTrajectoryOptimizerOptions& options = {});

  const CorridorTrajectoryOptimizerOptions& options() const { return options_; }

  // `input.options` is replaced by options().formulation.
  CorridorTrajectoryResult Optimize(const BezierCorridorInput& input) const;

  // The same for a corridor of 2-D boxes with the junction-centre durations of time
  // allocation (one per box), from rest to rest unless boundary states are set afterwards.
  CorridorTrajectoryResult Optimize(const Corridor& corridor, const Eigen::Vector2d& start,
                                    const Eigen::Vector2d& goal,
                                    const std::vector<double>& durations,
                                    const KinematicLimits& limits) const;

 private:
  const QpSolver& solver_;
  QpSettings settings_;
  CorridorTrajectoryOptimizerOptions options_;
};

// The formulation's input for a corridor (boxes in world metres), rest to rest.
BezierCorridorInput MakeBezierCorridorInput(const Corridor& corridor,
                                            const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal,
                                            const std::vector<double>& durations,
                                            const KinematicLimits& limits,
                                            const BezierCorridorOptions& options = {});

}  // namespace trajlab
