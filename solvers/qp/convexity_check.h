// Is the QP's P positive semidefinite? Every trajlab backend assumes it (qp_problem.h); on a
// non-convex P an interior point or ADMM iteration diverges with unrelated messages and a
// local NLP solver reports a stationary point as success, so QpSolver::Solve rejects such a
// problem up front with status invalid_input.
//
// Test: the sparse LDLᵀ factorisation (AMD ordering, no pivoting) of P + δI with
// δ = kConvexityShift · max|P_ij|. By Sylvester's law of inertia P + δI is positive definite
// exactly when all n pivots of D are positive, i.e. when λ_min(P) > −δ. The shift accepts
// the rounding noise of a singular PSD P (a minimum-snap P has a null space: polynomials of
// low degree cost nothing): LDLᵀ of a positive definite matrix is backward stable, the
// computed pivots are those of P + δI + E with ‖E‖ ≲ n·u·‖P‖ (u = 1.1e-16), about 1e-12‖P‖
// at n = 10⁴, four orders of magnitude below δ. A negative eigenvalue below −δ is reported.
#pragma once

#include <string>

#include "solvers/qp/qp_problem.h"

namespace trajlab {

// Relative shift δ / max|P_ij| (see above).
inline constexpr double kConvexityShift = 1e-8;

// True when the symmetric matrix given by its upper triangle (n×n CSC, entries below the
// diagonal ignored) is positive semidefinite up to the shift; false with the reason
// otherwise (the number of non-positive pivots of P + δI).
bool IsPositiveSemidefinite(const SparseMatrix& upper, std::string* why);

}  // namespace trajlab
