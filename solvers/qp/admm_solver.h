// Backend `admm`: trajlab's own operator-splitting QP solver, the OSQP algorithm of
// Stellato, Banjac, Goulart, Bemporad and Boyd, "OSQP: an operator splitting solver for
// quadratic programs", Math. Prog. Comp. 12 (2020), written from the paper's Algorithm 1:
// ADMM whose x-step solves one quasi-definite KKT system [P + σI, Aᵀ; A, −diag(ρ)⁻¹],
// factorised once with SuiteSparse LDLᵀ under an AMD ordering, plus Ruiz equilibration,
// adaptive ρ, infeasibility certificates and solution polishing. The equations and their
// defaults are in docs/qp.md.
#pragma once

#include <string>

#include "solvers/qp/admm_options.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

class AdmmSolver : public QpSolver {
 public:
  AdmmSolver() = default;
  explicit AdmmSolver(const AdmmOptions& options) : options_(options) {}

  std::string name() const override { return "admm"; }
  QpCapabilities capabilities() const override;
  const AdmmOptions& options() const { return options_; }

 protected:
  // All working memory is allocated before the first iteration and lives in the call
  // (the solver object is stateless, so concurrent Solve() calls are safe).
  QpSolution DoSolve(const QpProblem& problem, const QpSettings& settings) const override;

 private:
  AdmmOptions options_;
};

}  // namespace trajlab
