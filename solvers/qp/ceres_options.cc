#include "solvers/qp/ceres_options.h"

#include <cmath>

#include "core/config/config_reader.h"
#include "solvers/qp/internal/pass_through_options.h"
#include "solvers/qp/internal/ceres_pass_through.h"

namespace trajlab {

bool CeresOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (!(initial_penalty > 0.0) || !std::isfinite(initial_penalty)) {
    return fail("initial_penalty must be a finite number > 0");
  }
  if (!(penalty_growth > 1.0) || !std::isfinite(penalty_growth)) {
    return fail("penalty_growth must be a finite number > 1");
  }
  if (!(max_penalty >= initial_penalty) || !std::isfinite(max_penalty)) {
    return fail("max_penalty must be finite and >= initial_penalty");
  }
  if (!(sufficient_decrease > 0.0 && sufficient_decrease < 1.0)) {
    return fail("sufficient_decrease must be in (0, 1)");
  }
  if (max_outer_iterations < 1) return fail("max_outer_iterations must be >= 1");
  if (max_inner_iterations < 1) return fail("max_inner_iterations must be >= 1");
  if (!(proximal_weight > 0.0) || !std::isfinite(proximal_weight)) {
    return fail("proximal_weight must be a finite number > 0");
  }
  if (!(pd_threshold > 0.0 && pd_threshold < 1.0)) return fail("pd_threshold must be in (0, 1)");
  if (!(certificate_tolerance > 0.0 && certificate_tolerance < 1.0)) {
    return fail("certificate_tolerance must be in (0, 1)");
  }
  if (dense_max_variables < 0) return fail("dense_max_variables must be >= 0");
  if (ceres_options.empty()) return true;
  ceres::Solver::Options solver_options;
  std::string reason;
  if (!qp_internal::ApplyCeresOptions(ceres_options, &solver_options, &reason)) return fail(reason);
  return true;
}

CeresOptions ReadCeresOptions(ConfigReader& r) {
  r.SetSchemaSection(r.path() + "[ceres]");
  CeresOptions o;
  o.initial_penalty = r.Number("initial_penalty", o.initial_penalty, NumberRange::Positive(), "",
                               "initial augmented-Lagrangian penalty ρ");
  o.penalty_growth = r.Number("penalty_growth", o.penalty_growth, {1.0, INFINITY, true, true},
                              "", "ρ grows by this when the violation did not shrink enough");
  o.max_penalty = r.Number("max_penalty", o.max_penalty, NumberRange::Positive(), "",
                           "cap of ρ (≥ initial_penalty)");
  o.sufficient_decrease = r.Number("sufficient_decrease", o.sufficient_decrease,
                                   {0.0, 1.0, true, true}, "",
                                   "required shrink factor of the violation per outer iteration");
  o.max_outer_iterations = r.Integer("max_outer_iterations", o.max_outer_iterations, 1,
                                     100000000, "multiplier updates (also capped by qp.max_iter)");
  o.max_inner_iterations = r.Integer("max_inner_iterations", o.max_inner_iterations, 1,
                                     100000000, "Levenberg-Marquardt iterations per update");
  o.proximal_weight = r.Number("proximal_weight", o.proximal_weight, NumberRange::Positive(), "",
                               "proximal weight when P is singular, relative to max P_jj");
  o.ceres_options = qp_internal::ReadPassThroughOptions(
      r, "ceres_options", "Ceres' own Solver::Options fields by name (name: value), "
      "applied last");
  r.RequireValid(o);
  return o;
}

}  // namespace trajlab
