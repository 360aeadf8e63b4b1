// Solution polishing of admm (OSQP paper §4.1; docs/qp.md, "Polishing") and its fallback, the
// projection of the ADMM point onto the equality rows. Both work on the scaled problem the
// iterations ran on and return unscaled (x, y) only when they pass trajlab's acceptance test.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "solvers/qp/internal/sparse_kernels.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

class QuasiDefiniteLdl;

namespace qp_internal {

// The scaled QP P̄ = c·D·P·D, Ā = E·A·D, q̄ = c·D·q, l̄ = E·l, ū = E·u (ruiz_scaling.h), and
// the problem it came from. Missing sides of l̄, ū are ±∞.
struct ScaledQp {
  const QpProblem& problem;
  const Csc& p;       // P̄, upper triangle
  const Csc& a;       // Ā
  const Csc& a_rows;  // Āᵀ (Ā by rows)
  const Eigen::VectorXd& q;
  const Eigen::VectorXd& l;
  const Eigen::VectorXd& u;
  const Eigen::VectorXd& d;
  const Eigen::VectorXd& e;
  const Eigen::VectorXd& e_inv;
  double cost_scale;
  const std::vector<char>& equality;  // row i has l = u
};

struct PolishOptions {
  double delta = 1e-6;      // δ > 0: regularisation of the polishing KKT systems
  int refine_iter = 3;      // iterative-refinement steps of each solve
  int max_corrections = 3;  // active-set corrections of the first guess
};

class SolutionPolisher {
 public:
  // (x, z, y): the converged ADMM iterate of `qp` (scaled). Every reference must outlive
  // the polisher.
  SolutionPolisher(const ScaledQp& qp, const QpSettings& settings, const PolishOptions& options,
                   const Eigen::VectorXd& x, const Eigen::VectorXd& z, const Eigen::VectorXd& y);

  // Guesses the active set from (z, y), solves the equality QP on it, corrects the guess, and
  // replaces solution->x, y when the result is at least as good. `outcome` says
  // "accepted: …" or "rejected: …".
  bool Polish(QpSolution* solution, std::string* outcome);

  // The closest point to the ADMM point (scaled, Euclidean) on which every equality row holds
  // exactly; replaces solution->x, y when it still passes the acceptance test. `report` says
  // what happened (empty when there was nothing to restore).
  bool RestoreEqualities(QpSolution* solution, std::string* report);

 private:
  void Unscale(const Eigen::VectorXd& xs, const Eigen::VectorXd& ys, Eigen::VectorXd* x,
               Eigen::VectorXd* y) const;
  // refine_iter + 1 steps of iterative refinement of t against the unregularised
  // K = [P̄ + proximal·I, Ā_Sᵀ; Ā_S, 0] (S = `rows`) with right-hand side (g_x, targets), each
  // solved with the regularised factorisation `ldl`.
  void RefineKktSolution(const std::vector<int>& rows, const Eigen::VectorXd& g_x,
                         const double* targets, double proximal, QuasiDefiniteLdl* ldl,
                         Eigen::VectorXd* t) const;
  bool PolishSolve(const std::vector<int>& active, const std::vector<int>& state,
                   Eigen::VectorXd* xs, Eigen::VectorXd* ys, std::string* error);

  const QpProblem& problem_;
  const Csc& p_;
  const Csc& a_;
  const Csc& a_rows_;
  const Eigen::VectorXd& q_;
  const Eigen::VectorXd& l_;
  const Eigen::VectorXd& u_;
  const Eigen::VectorXd& d_;
  const Eigen::VectorXd& e_;
  const Eigen::VectorXd& e_inv_;
  const double cost_scale_;
  const std::vector<char>& equality_;
  const QpSettings& settings_;
  const PolishOptions options_;
  const Eigen::VectorXd& x_;
  const Eigen::VectorXd& z_;
  const Eigen::VectorXd& y_;
  const int n_;
  const int m_;
};

}  // namespace qp_internal
}  // namespace trajlab
