#include "solvers/qp/ipm_options.h"

#include <cmath>

#include "core/config/config_reader.h"
#include "solvers/qp/internal/certificate_keys.h"

namespace trajlab {

bool IpmOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!(step_fraction > 0.0 && step_fraction < 1.0)) return fail("step_fraction must lie in (0, 1)");
  if (!positive(primal_regularization)) return fail("primal_regularization must be > 0");
  if (!positive(dual_regularization)) return fail("dual_regularization must be > 0");
  if (refinement_steps < 0) return fail("refinement_steps must be >= 0");
  if (!positive(gap_factor)) return fail("gap_factor must be > 0");
  if (!positive(eps_prim_inf) || !positive(eps_dual_inf)) {
    return fail("eps_prim_inf and eps_dual_inf must be > 0");
  }
  if (!(infeasibility_growth > 1.0) || !std::isfinite(infeasibility_growth)) {
    return fail("infeasibility_growth must be > 1");
  }
  if (stall_iterations <= 0) return fail("stall_iterations must be positive");
  if (!positive(infinity)) return fail("infinity must be > 0");
  return true;
}

IpmOptions ReadIpmOptions(ConfigReader& r) {
  r.SetSchemaSection(r.path() + "[ipm]");
  IpmOptions o;
  o.step_fraction = r.Number("step_fraction", o.step_fraction, {0.0, 1.0, true, true}, "",
                             "fraction of the way to the boundary of s, λ ≥ 0 per step");
  o.primal_regularization =
      r.Number("primal_regularization", o.primal_regularization, NumberRange::Positive(), "",
               "δ_x added to the diagonal of P in the Newton system");
  o.dual_regularization =
      r.Number("dual_regularization", o.dual_regularization, NumberRange::Positive(), "",
               "δ_y: least (2,2) diagonal of the Newton system (equality rows)");
  o.refinement_steps = r.Integer("refinement_steps", o.refinement_steps, 0, 1000,
                                 "most iterative-refinement steps per Newton solve (each "
                                 "stops once exact to rounding)");
  o.gap_factor = r.Number("gap_factor", o.gap_factor, NumberRange::Positive(), "",
                          "complementarity tolerance relative to the residual tolerance");
  o.infeasibility_growth =
      r.Number("infeasibility_growth", o.infeasibility_growth, {1.0, INFINITY, true, true}, "",
               "growth of the multipliers (or of x) before certificates are tested");
  o.stall_iterations = r.Integer("stall_iterations", o.stall_iterations, 1, 1000000,
                                 "iterations without progress before giving up");
  qp_internal::ReadCertificateKeys(r, &o);
  r.RequireValid(o);
  return o;
}

}  // namespace trajlab
