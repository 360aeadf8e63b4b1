#include "solvers/qp/admm_options.h"

#include <cmath>

#include "core/config/config_reader.h"
#include "solvers/qp/internal/certificate_keys.h"

namespace trajlab {

bool AdmmOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(rho)) return fail("rho must be > 0");
  if (!positive(sigma)) return fail("sigma must be > 0");
  if (!(alpha > 0.0 && alpha < 2.0)) return fail("alpha must lie in (0, 2)");
  if (!positive(rho_min) || !positive(rho_max) || rho_min > rho_max) {
    return fail("need 0 < rho_min <= rho_max");
  }
  if (!(rho >= rho_min && rho <= rho_max)) return fail("rho must lie in [rho_min, rho_max]");
  if (!(equality_rho_factor >= 1.0) || !std::isfinite(equality_rho_factor)) {
    return fail("equality_rho_factor must be >= 1");
  }
  if (adaptive_rho_interval <= 0) return fail("adaptive_rho_interval must be positive");
  if (!(adaptive_rho_tolerance > 1.0) || !std::isfinite(adaptive_rho_tolerance)) {
    return fail("adaptive_rho_tolerance must be > 1");
  }
  if (scaling_iterations < 0) return fail("scaling_iterations must be >= 0");
  if (check_termination <= 0) return fail("check_termination must be positive");
  if (!positive(polish_delta)) return fail("polish_delta must be > 0");
  if (polish_refine_iter < 0) return fail("polish_refine_iter must be >= 0");
  if (polish_max_corrections < 0) return fail("polish_max_corrections must be >= 0");
  if (!positive(eps_prim_inf)) return fail("eps_prim_inf must be > 0");
  if (!positive(eps_dual_inf)) return fail("eps_dual_inf must be > 0");
  if (!(infinity > 0.0)) return fail("infinity must be > 0");
  return true;
}

AdmmOptions ReadAdmmOptions(ConfigReader& r) {
  r.SetSchemaSection(r.path() + "[admm]");
  AdmmOptions o;
  o.rho = r.Number("rho", o.rho, NumberRange::Positive(), "", "initial ADMM step ρ");
  o.sigma = r.Number("sigma", o.sigma, NumberRange::Positive(), "", "σ: x-step regularisation");
  o.alpha = r.Number("alpha", o.alpha, {0.0, 2.0, true, true}, "", "over-relaxation α");
  o.rho_min = r.Number("rho_min", o.rho_min, NumberRange::Positive(), "",
                       "ρ of free rows; lower clamp of ρ");
  o.rho_max = r.Number("rho_max", o.rho_max, NumberRange::Positive(), "",
                       "upper clamp of the adaptive ρ");
  o.equality_rho_factor = r.Number("equality_rho_factor", o.equality_rho_factor,
                                   NumberRange::AtLeast(1.0), "", "equality rows use this × ρ");
  o.adaptive_rho = r.Bool("adaptive_rho", o.adaptive_rho,
                          "rebalance ρ from the residual ratio (refactorises)");
  o.adaptive_rho_interval = r.Integer("adaptive_rho_interval", o.adaptive_rho_interval, 1,
                                      1000000, "iterations between ρ estimates");
  o.adaptive_rho_tolerance =
      r.Number("adaptive_rho_tolerance", o.adaptive_rho_tolerance, {1.0, INFINITY, true, true},
               "", "refactorise only when ρ changes by more");
  o.scaling_iterations = r.Integer("scaling_iterations", o.scaling_iterations, 0, 1000,
                                   "Ruiz equilibration passes (0 = none)");
  o.variable_scaling = r.Bool("variable_scaling", o.variable_scaling,
                              "Ruiz passes also scale the variables");
  o.check_termination = r.Integer("check_termination", o.check_termination, 1, 1000000,
                                  "iterations between termination checks");
  o.polish = r.Bool("polish", o.polish, "polish the converged solution");
  o.polish_delta = r.Number("polish_delta", o.polish_delta, NumberRange::Positive(), "",
                            "δ: regularisation of the polishing system");
  o.polish_refine_iter = r.Integer("polish_refine_iter", o.polish_refine_iter, 0, 1000,
                                   "iterative-refinement steps of polishing");
  qp_internal::ReadCertificateKeys(r, &o);
  r.RequireValid(o);
  return o;
}

}  // namespace trajlab
