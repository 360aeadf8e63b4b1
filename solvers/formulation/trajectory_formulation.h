// The trajectory-formulation interface (paper Fig. 1, the last stage before the QP backend):
// from the planning front end's output (waypoint polyline, corridor), the boundary states,
// the limits and one duration per segment, build a QP, solve it with a given backend and
// recover the trajectory. Optimize() is the one entry point: it validates the input against
// what the type declares it needs, times the call, runs DoOptimize() and checks the result
// (house style of QpSolver::Solve / TimeAllocator::Allocate).
//
// The pipeline never branches on the type: it asks the formulation which points its
// segments join (SegmentPoints, the input of time allocation), whether it needs a corridor,
// its continuity and boundary orders, and how its result is verified (PrepareVerification,
// Verify). Types: `min_snap` (paper §2.2) and `bezier_corridor` (§2.3); others are added to
// FormulationRegistry() (solvers/formulation/formulation_registry.h, docs/extending.md).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/bezier_trajectory.h"
#include "core/config/config_reader.h"
#include "core/corridor.h"
#include "core/kinematic_limits.h"
#include "core/polynomial_trajectory.h"
#include "core/status.h"
#include "core/trajectory_verification.h"
#include "solvers/formulation/constraint_row.h"
#include "solvers/qp/qp_problem.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

// What a type is, declared once (the pipeline and the config checks read it).
struct FormulationTraits {
  bool needs_corridor = false;        // Optimize() needs input.corridor (segment = box)
  bool has_inequality_rows = false;   // its QP has l < u rows: the backend must support them
  int degree = 0;                     // n of every segment
  int derivative_order = 0;           // k: the cost is Σ_j ∫‖p^(k)‖² dt
  int continuity_order = 0;           // derivatives 0..this continuous by construction
  int boundary_order = 0;             // derivatives 0..this fixed (at rest) at start and goal
  bool retries_infeasible = false;    // re-solves an infeasible QP itself with longer durations
                                      // (bezier_corridor's time_scaling_retry)
};

// The front end's output for one query: what every formulation may read.
struct FormulationInput {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  Eigen::Matrix2Xd waypoints;          // start, the inner simplified waypoints, goal (≥ 2)
  const Corridor* corridor = nullptr;  // the safety corridor (traits().needs_corridor)
  KinematicLimits limits;              // the robot's limits
};

// The QP side of one Optimize() call (for a formulation that retries, the last solve).
struct FormulationQpRecord {
  QpSolution solution;           // the backend's answer (after any equality projection)
  int variables = 0;
  int constraints = 0;
  int tries = 0;                 // re-solves with lengthened durations (0: the first answer)
  double time_scale = 1.0;       // Σ durations used / Σ durations given
  int lengthened_segments = 0;   // segments lengthened at least once by those re-solves
  std::string infeasibility;     // the first infeasible solve's message, if any
  std::vector<TightConstraint> tightest;  // and the constraints its evidence points at
};

struct FormulationResult {
  Status status = Status::kSolverError;
  std::string message;              // why, when status is not kSuccess
  PolynomialTrajectory trajectory;  // τ-monomial form; empty when no solution vector came
  BezierTrajectory control_points;  // the Bernstein form, for types that optimise it
                                    // (bezier_corridor); empty otherwise
  double cost = 0.0;                // Σ_j ∫‖p^(k)‖² dt of `trajectory` (exact)
  std::vector<double> durations;    // s, the durations of `trajectory`
  FormulationQpRecord qp;
  double build_time_s = 0.0;        // building and recovering (all tries)
  double solve_time_s = 0.0;        // the backend's solves (all tries)
  double total_time_s = 0.0;        // the whole Optimize() call
  // A time optimiser's deadline (settings.deadline) ended its search early: status success
  // keeps its best accepted answer so far (valid, only slower), kTimeLimit means it had none.
  bool time_limited = false;

  // A QP was built and the backend answered (else the failure came before the solve).
  bool solved() const { return !qp.solution.backend.empty(); }
};

class TrajectoryFormulation {
 public:
  virtual ~TrajectoryFormulation() = default;
  virtual std::string name() const = 0;
  virtual FormulationTraits traits() const = 0;

  // The points the segments join, 2 × (segments + 1), start first and goal last: the input
  // of time allocation. Needs a valid input (the corridor when traits().needs_corridor).
  virtual Eigen::Matrix2Xd SegmentPoints(const FormulationInput& input) const = 0;

  // Whether the type can honour `limits` with its options (e.g. a jerk limit needs
  // robot.j_max > 0); false with the reason otherwise. Checked when a config is read.
  virtual bool SupportsLimits(const KinematicLimits& /*limits*/, std::string* /*why*/) const {
    return true;
  }

  // Build → solve with `solver` → recover, for one duration per segment of SegmentPoints().
  // Invalid input (no corridor when one is needed, wrong number of durations, non-finite
  // values) → kInvalidInput; otherwise the status is the formulation's (the QP's, or
  // infeasible after its own retries).
  FormulationResult Optimize(const FormulationInput& input, const std::vector<double>& durations,
                             const QpSolver& solver, const QpSettings& settings) const;

  // The QP that Optimize() gives the backend for exactly these durations (no retries), so
  // that it can be exported (solvers/qp/qp_json.h) and solved elsewhere.
  virtual Status BuildQp(const FormulationInput& input, const std::vector<double>& durations,
                         QpProblem* problem, std::string* message) const = 0;

  // What verification judges for this type: adds the corridor boxes the trajectory promises
  // to stay in and relaxes the tolerances of what it does not promise (min_snap promises
  // neither limits nor clearance, the paper's point in §2.3).
  virtual void PrepareVerification(const FormulationInput& input,
                                   TrajectoryVerificationInput* verification,
                                   VerificationTolerances* tolerances) const = 0;

  // Verifies a result's trajectory (exactly on its control points where the type has them;
  // `control_points` is empty for types without a Bernstein form).
  virtual TrajectoryVerificationReport Verify(const PolynomialTrajectory& trajectory,
                                              const BezierTrajectory& control_points,
                                              const TrajectoryVerifier& verifier,
                                              const TrajectoryVerificationInput& input) const;

 protected:
  // Called with a validated input and durations. Fills everything but total_time_s.
  virtual FormulationResult DoOptimize(const FormulationInput& input,
                                       const std::vector<double>& durations,
                                       const QpSolver& solver,
                                       const QpSettings& settings) const = 0;
};

// The keys every formulation reads (`degree`, `minimize`), documented once under the
// `formulation` section of docs/configs.md; `defaults` are the type's own.
struct PolynomialOrder {
  int degree = 7;            // n
  int derivative_order = 4;  // k (minimize: snap 4, jerk 3, acceleration 2)
};
PolynomialOrder ReadPolynomialOrder(ConfigReader& reader, const PolynomialOrder& defaults);

}  // namespace trajlab
