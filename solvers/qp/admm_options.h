// The options of backend `admm` (admm_solver.h) and their config reader: the keys of
// qp[admm] in docs/configs.md, the equations they tune in docs/qp.md.
#pragma once

#include <string>

namespace trajlab {

class ConfigReader;

// Tuning of the algorithm. The tolerances eps_abs / eps_rel, max_iter, time_limit,
// warm start and verbosity come from the common QpSettings.
struct AdmmOptions {
  double rho = 0.1;                   // initial ADMM step ρ of inequality rows (scaled problem)
  double sigma = 1e-6;                // σ > 0: x-step regularisation, keeps the KKT system
                                      // quasi-definite when P is singular
  double alpha = 1.6;                 // over-relaxation α ∈ (0, 2)
  double rho_min = 1e-6;              // ρ of free rows (l = −∞, u = +∞); lower clamp of ρ
  double rho_max = 1e6;               // upper clamp of the adaptive ρ
  double equality_rho_factor = 1e3;   // equality rows (l = u) use this · ρ
  bool adaptive_rho = true;           // rebalance ρ from the residual ratio, refactorise
  int adaptive_rho_interval = 10;     // iterations between ρ estimates (10 rather than 25:
                                      // 75 instead of 100 iterations on the 100-segment
                                      // corridor QP, bench/qp_benchmark)
  double adaptive_rho_tolerance = 5.0;  // refactorise only when ρ changes by more than this
                                        // factor (> 1)
  // Fold inequality rows whose columns pairwise share a nonzero of P (box rows, rows inside
  // one segment's Hessian block) into the (1,1) block of the KKT system as ρᵢĀᵢᵀĀᵢ
  // instead of keeping them as rows: the same iterates, a smaller system to factorise and
  // solve (docs/qp.md, "Reduced KKT system").
  bool fold_rows = true;
  int scaling_iterations = 10;        // Ruiz equilibration passes; 0 = no scaling
  // Whether the Ruiz passes also scale the variables (D), as in the paper, or only the rows
  // of A (E) and the cost. Off by default: on trajectory QPs (τ-normalised polynomial
  // coefficients, singular P with dominant high-order columns) scaling the variables slows
  // ADMM about tenfold (bench/qp_benchmark: 740 vs 65 iterations on the 100-segment
  // corridor QP); on the Maros–Mészáros problems it helps only QAFIRO (135 vs 335).
  bool variable_scaling = false;
  int check_termination = 5;          // iterations between termination / infeasibility checks
  bool polish = false;                // polish the converged solution (kept only if better);
                                      // off as in OSQP: it costs about one extra
                                      // factorisation, but makes r_p, r_d ~1e-12 when the
                                      // active set is guessed right
  double polish_delta = 1e-6;         // δ > 0: regularisation of the polishing KKT system
  int polish_refine_iter = 3;         // iterative-refinement steps of the polishing solve
  int polish_max_corrections = 3;     // active-set corrections of the polishing guess (each
                                      // one more factorisation); 0 = the paper's single guess
  bool polish_restore_equalities = true;  // when the polished point is rejected, project the
                                          // ADMM point onto the equality rows (l = u) instead,
                                          // kept if it still meets the tolerances
  double eps_prim_inf = 1e-5;         // tolerance of the primal infeasibility certificate
  double eps_dual_inf = 1e-5;         // tolerance of the dual infeasibility certificate
  double infinity = 1e20;             // |bound| ≥ this counts as ±∞ (free sides of rows)

  bool IsValid(std::string* why) const;
};
// Reads the qp[admm] keys from `reader` (the `qp` section), then RequireValid: ConfigError
// naming the key or rule otherwise.
AdmmOptions ReadAdmmOptions(ConfigReader& reader);

}  // namespace trajlab
