// The `ceres` QP backend: Ceres Solver (Levenberg–Marquardt on a least-squares problem) inside
// an augmented-Lagrangian outer loop. The objective becomes ½‖Rx + d‖² with RᵀR = P + σI
// (a sparse Cholesky factor); σ > 0 only when P is not safely positive definite, and then the
// term ½σ‖x − x_k‖² is a proximal term re-centred at every outer iteration (proximal method of
// multipliers), so it vanishes at convergence. Rows of A enter as shifted-penalty residuals.
// Formulas, limits and tolerances: docs/qp_backends.md. Ceres headers stay in the .cc file.
#pragma once

#include <memory>
#include <string>

#include "solvers/qp/ceres_options.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

// Capabilities: equalities, inequalities, sparse, no size limit, duals (the AL multipliers),
// warm start (x0 as starting point, y0 as initial multipliers), thread-safe.
std::unique_ptr<QpSolver> MakeCeresSolver(const CeresOptions& options = {});

}  // namespace trajlab
