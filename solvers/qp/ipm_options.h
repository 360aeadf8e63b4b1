// The options of backend `ipm` (ipm_solver.h) and their config reader: the keys of qp[ipm]
// in docs/configs.md, their meaning in docs/qp_ipm.md.
#pragma once

#include <string>

namespace trajlab {

class ConfigReader;

// The tolerances eps_abs / eps_rel, max_iter and time_limit come from QpSettings.
struct IpmOptions {
  double step_fraction = 0.995;    // τ ∈ (0, 1): fraction of the way to the boundary of s, λ ≥ 0
  double primal_regularization = 1e-6;  // δ_x > 0 on the (1,1) block (P may be singular)
  double dual_regularization = 1e-9;    // δ_y > 0 on equality rows (A may be rank deficient)
  int refinement_steps = 10;       // most iterative-refinement steps per solve against δ = 0
                                   // (each solve stops once its residual is at rounding)
  double gap_factor = 1e-2;        // complementarity tolerance, relative to the residual one
  double eps_prim_inf = 1e-6;      // tolerance of the primal infeasibility certificate
  double eps_dual_inf = 1e-6;      // tolerance of the dual infeasibility certificate
  double infeasibility_growth = 1e3;  // ‖y‖ (or ‖x‖) must have grown by this factor before
                                      // a certificate is tested (the tests themselves are
                                      // strict; this only saves their cost early on)
  int stall_iterations = 30;       // consecutive iterations without a 1 % decrease of the
                                   // merit max(r_p, r_d, μ) before giving up
  double infinity = 1e20;          // |bound| ≥ this counts as ±∞

  bool IsValid(std::string* why) const;
};
// Reads the qp[ipm] keys from `reader` (the `qp` section), then RequireValid.
IpmOptions ReadIpmOptions(ConfigReader& reader);

}  // namespace trajlab
