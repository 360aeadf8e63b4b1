// Backend `kkt`: a direct solver for equality-constrained QPs (minimise ½xᵀPx + qᵀx subject
// to Ax = b, rows with l = u; free rows l = −∞, u = +∞ are ignored). It solves the KKT system
//
//   K [x; y] = [−q; b],   K = [P  Aᵀ; A  0],
//
// whose y is the multiplier of OSQP's sign convention (Px + q + Aᵀy = 0). K is symmetric
// indefinite and, for trajectory problems, badly scaled and ill-conditioned (a minimum-snap
// Hessian spans T^-7 over the segments; high monomial degrees are Hilbert-like), so:
//  1. Ruiz equilibration K̂ = S K S (S diagonal, every row's largest entry → 1);
//  2. first, the regularised K̂ + diag(+δI, −δI) (quasi-definite for P ⪰ 0) by sparse LDLᵀ
//     with AMD ordering: it keeps the band of trajectory KKT systems (linear time) and, refined
//     as in 3., converges on well-conditioned problems; when it does not (the 0.1–100 s stress
//     problems, cond(K̂) ≈ 1e8–1e9), UMFPACK's sparse LU of the exact K̂ with threshold
//     partial pivoting (robust for indefinite K, but its column ordering fills in);
//  3. mixed-precision iterative refinement: the residual b − Kz of the ORIGINAL K is
//     accumulated in long double and z kept in long double, so the result is the solution
//     of the given system to double precision as long as the factorisation contracts the
//     error, however ill-conditioned K is;
//  4. if K is singular (UMFPACK finds a zero pivot) or the refinement does not converge, a
//     second factorisation of K̂ + diag(+δI, −δI), still refined against the exact K: this
//     converges on consistent singular systems (repeated constraints).
// A residual that neither attempt removes means an inconsistent system: kInfeasible (Ax = b
// has no solution) or kUnbounded (the objective is unbounded below on Ax = b), with the
// residual in the message. Inequality rows are declared unsupported (Solve() answers
// kUnsupported). The backend ignores QpSettings' iteration and time limits (a direct solve).
#pragma once

#include <string>

#include "solvers/qp/kkt_options.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

class KktSolver : public QpSolver {
 public:
  KktSolver() = default;
  explicit KktSolver(const KktSolverOptions& options) : options_(options) {}

  std::string name() const override { return "kkt"; }
  QpCapabilities capabilities() const override;
  const KktSolverOptions& options() const { return options_; }

 protected:
  // Stateless: every buffer lives in the call, so concurrent Solve() calls are safe.
  // `iterations` reports the refinement steps taken.
  QpSolution DoSolve(const QpProblem& problem, const QpSettings& settings) const override;

 private:
  KktSolverOptions options_;
};

}  // namespace trajlab
