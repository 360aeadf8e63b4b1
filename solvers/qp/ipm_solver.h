// Backend `ipm`: trajlab's own primal-dual interior-point method for the common QP form
//   minimise ½xᵀPx + qᵀx  subject to  l ≤ Ax ≤ u,
// Mehrotra's predictor-corrector (Mehrotra, "On the implementation of a primal-dual interior
// point method", SIAM J. Optim. 2 (1992); for QPs as in Nocedal & Wright, Numerical
// Optimization, 2nd ed., §16.6, Algorithm 16.4), written from the algorithm, not from any code.
//
// Every finite side of an inequality row gets a slack and a multiplier,
//   A_i x − s_l = l_i, A_i x + s_u = u_i,  s, λ ≥ 0,  y_i = λ_u − λ_l  (OSQP's sign convention),
// equality rows (l = u) a free multiplier; free rows are dropped. Eliminating the slacks and
// their multipliers from each Newton system leaves one quasi-definite system
//   [P + δ_x I, Aᵀ; A, −D] [dx; dy] = [−r_d; −g/W],   D_i = 1/W_i,  W_i = λ_l/s_l + λ_u/s_u
// (D_i = δ_y on equality rows), whose sparsity pattern never changes: AMD and the symbolic
// LDLᵀ (solvers/qp/quasidefinite_ldl.h) run once, and each iteration is one numeric
// factorisation and two solves (predictor, corrector), each refined against the unregularised
// system. Rows of A are scaled to unit ∞-norm first.
//
// Termination: trajlab's own residual test (ResidualsWithinTolerance: r_p, r_d within
// eps_abs + eps_rel·scale) AND a complementarity Σ sλ below gap_factor × (eps_abs + eps_rel ×
// the objective's magnitude) — an interior point with a large gap passes the residual tests
// without being optimal. Infeasibility: the same certificates as admm (Farkas direction
// y/‖y‖ or the last dy once ‖y‖ has grown by infeasibility_growth, returned as y; a recession
// direction x/‖x‖ or dx/‖dx‖, flat relative to P's own scale, once ‖x‖ has),
// else a stall (no progress for stall_iterations) ends with kSolverError at the last point.
#pragma once

#include <string>

#include "solvers/qp/ipm_options.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

class IpmSolver : public QpSolver {
 public:
  IpmSolver() = default;
  explicit IpmSolver(const IpmOptions& options) : options_(options) {}

  std::string name() const override { return "ipm"; }
  QpCapabilities capabilities() const override;
  const IpmOptions& options() const { return options_; }

 protected:
  // Stateless: every buffer lives in the call, so concurrent Solve() calls are safe.
  // `iterations` counts Newton iterations (one factorisation each).
  QpSolution DoSolve(const QpProblem& problem, const QpSettings& settings) const override;

 private:
  IpmOptions options_;
};

}  // namespace trajlab
