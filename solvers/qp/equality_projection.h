// Exact feasibility of the equality rows after an iterative solve.
//
// An operator-splitting backend (admm) meets its rows only to its tolerance; for a trajectory
// QP those rows are the continuity and boundary conditions (paper eqs. 9–10), and a residual
// of 1e-9 in the control points becomes a jerk jump of n(n−1)(n−2)/T³ times that at a joint.
// The minimum-norm correction onto {x : A_E x = b_E},
//
//   x ← x − A_Eᵀ (A_E A_Eᵀ)⁻¹ (A_E x − b_E),
//
// makes them hold to working precision while moving x by no more than the equality residual
// (scaled by the rows' conditioning): inequality rows change by at most that much.
#pragma once

#include <string>

#include <Eigen/Core>

#include "solvers/qp/qp_problem.h"

namespace trajlab {

struct EqualityProjection {
  bool applied = false;        // false: no equality rows, or A_E A_Eᵀ singular (x unchanged)
  std::string method;          // "objective_metric" or "euclidean" (when applied)
  double residual_before = 0;  // ‖A_E x − b_E‖∞ before
  double residual_after = 0;   // ... and after (= before when not applied)
  double step = 0;             // ‖Δx‖∞
  std::string message;         // why not applied
};

// Projects `x` (size num_variables) onto the equality rows (l = u) of `problem`; one
// refinement pass. `x` is left unchanged when the projection would not reduce the residual.
EqualityProjection ProjectOntoEqualityRows(const QpProblem& problem, Eigen::VectorXd* x);

// The same correction measured in the objective's metric, with the multipliers `y` (size
// num_constraints) kept consistent. The Euclidean step changes the stationarity residual
// Px + q + Aᵀy by PΔx, which on a snap Hessian's stiff directions (eigenvalues ~1e7 against a
// gradient of ~1) is as large as the gradient itself; this one solves
//
//   min ½ Δxᵀ(P + μI)Δx  s.t.  A_E Δx = −(A_E x − b_E),  A_H Δx = 0,
//
// H = the inequality rows at the bound their multiplier's sign names (held where they are),
// μ = 1e-9·max(1, max P_ii), and adds the step's multipliers λ to y_E, y_H, so that the
// residual changes by μΔx only. Kept only when the equality rows then hold to 1e-10·(1 + ‖b_E‖∞)
// and no other row is violated by more than before plus the equality residual (what the
// Euclidean step can cost); otherwise this falls back to the Euclidean projection above
// (y unchanged). `method` says which one was applied.
EqualityProjection ProjectOntoEqualityRows(const QpProblem& problem, Eigen::VectorXd* x,
                                           Eigen::VectorXd* y);

}  // namespace trajlab
