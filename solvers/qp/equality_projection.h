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
  double residual_before = 0;  // ‖A_E x − b_E‖∞ before
  double residual_after = 0;   // ... and after (= before when not applied)
  double step = 0;             // ‖Δx‖∞
  std::string message;         // why not applied
};

// Projects `x` (size num_variables) onto the equality rows (l = u) of `problem`; one
// refinement pass. `x` is left unchanged when the projection would not reduce the residual.
EqualityProjection ProjectOntoEqualityRows(const QpProblem& problem, Eigen::VectorXd* x);

}  // namespace trajlab
