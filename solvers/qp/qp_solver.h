// The QP backend interface. Solve() is the one entry point: it validates the problem,
// checks the backend's declared capabilities, times the call, runs DoSolve(), then
// recomputes the residuals itself (never trusting the backend) and downgrades a
// backend's "success" to kApproximate when those residuals or the duality gap exceed the
// tolerances (ResidualsWithinTolerance).
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/status.h"
#include "solvers/qp/qp_problem.h"
#include "solvers/qp/qp_settings.h"

namespace trajlab {

// Residuals computed by trajlab from (x, y) alone, for every backend alike (qpbenchmark
// definitions, dual sign convention of OSQP: stationarity Px + q + Aᵀy = 0, y ≥ 0 on
// active upper bounds, y ≤ 0 on active lower bounds).
struct QpResiduals {
  double primal = 0.0;   // r_p = max(‖(Ax−u)⁺‖∞, ‖(l−Ax)⁺‖∞)
  double dual = 0.0;     // r_d = ‖Px + q + Aᵀy‖∞
  double gap = 0.0;      // |xᵀPx + qᵀx + uᵀy⁺ + lᵀy⁻| (0·∞ taken as 0)
  double objective = 0.0;
};

QpResiduals ComputeResiduals(const QpProblem& problem, const Eigen::VectorXd& x,
                             const Eigen::VectorXd& y);

// True when the residuals meet eps_abs + eps_rel·scale (OSQP-style scaled tolerances):
// r_p ≤ eps_abs + eps_rel·max(‖Ax‖∞, ‖Π(Ax)‖∞) (Π = projection onto [l, u]),
// r_d ≤ eps_abs + eps_rel·max(‖Px‖∞, ‖Aᵀy‖∞, ‖q‖∞) and
// gap ≤ eps_abs + eps_rel·max(|xᵀPx|, |qᵀx|, |uᵀy⁺ + lᵀy⁻|) (qpbenchmark's success).
// check_dual = false judges the primal residual only (for backends that return no duals).
bool ResidualsWithinTolerance(const QpProblem& problem, const Eigen::VectorXd& x,
                              const Eigen::VectorXd& y, const QpSettings& settings,
                              bool check_dual = true);

// A recession direction d of an "unbounded" certificate must be flat relative to the
// problem's own curvature, ‖Pd‖∞ ≤ kFlatCurvature·max|Pᵢⱼ|·‖d‖∞, besides the backend's
// tolerance test: with a small but positive curvature (P = 1e-8, q = −1: the minimum is at
// 1e8) the absolute tests of the certificates pass and would call a bounded QP unbounded.
constexpr double kFlatCurvature = 1e-9;

// max |Pᵢⱼ| over the stored entries (0 for an empty matrix).
double MaxAbsEntry(const SparseMatrix& matrix);

struct QpSolution {
  Status status = Status::kSolverError;
  std::string message;       // why, when status is not kSuccess
  std::string backend;       // registered name of the backend that produced it
  Eigen::VectorXd x;         // primal solution (size n) when available
  Eigen::VectorXd y;         // dual solution (size m) when available
  double objective = 0.0;    // trajlab's evaluation of the objective at x
  QpResiduals residuals;     // trajlab's residuals at (x, y)
  int iterations = 0;        // backend iterations (backend-specific unit)
  double solve_time_s = 0.0; // wall time of the whole Solve() call
  // Solution polishing (admm's `polish` option). polished is true only when the returned
  // (x, y) is the polished point; when polishing ran but its point was rejected (it failed or
  // was worse) the unpolished solution is returned and polish_report says why.
  bool polish_attempted = false;
  bool polished = false;
  std::string polish_report;  // "accepted: …" / "rejected: …", empty when not attempted
};

// What a backend can do; Solve() answers kUnsupported for anything outside it.
struct QpCapabilities {
  bool equality_constraints = true;
  bool inequality_constraints = true;
  bool sparse = true;            // exploits sparsity (dense backends declare false)
  int max_variables = 0;         // 0 = no limit
  bool warm_start = false;
  bool duals = true;             // returns y
  bool thread_safe = true;       // may run concurrently with other instances
};

// For DoSolve implementations: when `options` (a backend's Options struct) is invalid, sets
// `solution` to invalid_input with the message "<backend> options: <why>" and returns true.
template <class Options>
bool RejectInvalidOptions(const Options& options, const std::string& backend,
                          QpSolution* solution) {
  std::string why;
  if (options.IsValid(&why)) return false;
  solution->status = Status::kInvalidInput;
  solution->message = backend + " options: " + why;
  return true;
}

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual std::string name() const = 0;
  virtual QpCapabilities capabilities() const = 0;

  // Validates, checks capabilities, times, calls DoSolve, recomputes residuals. With a
  // settings.deadline: kTimeLimit without calling DoSolve once it has passed, else DoSolve
  // sees time_limit = min(time_limit, the time remaining) (a direct backend that ignores
  // time limits, kkt, is bounded only by the first check).
  QpSolution Solve(const QpProblem& problem, const QpSettings& settings) const;

 protected:
  // Called with a validated problem whose P holds only its upper triangle. Implementations
  // fill status, message, x, y and iterations; the rest is filled by Solve().
  virtual QpSolution DoSolve(const QpProblem& problem, const QpSettings& settings) const = 0;
};

}  // namespace trajlab
