#include "solvers/qp/nlopt_options.h"

#include <cmath>

#include "core/config/config_reader.h"
#include "solvers/qp/internal/pass_through_options.h"
#include "solvers/qp/internal/nlopt_pass_through.h"

namespace trajlab {

bool NloptOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (max_variables < 1 || max_variables > 2000) return fail("max_variables must be in 1..2000");
  if (!(ftol_rel >= 0.0) || !(xtol_rel >= 0.0)) return fail("ftol_rel and xtol_rel must be >= 0");
  if (ftol_rel == 0.0 && xtol_rel == 0.0) {
    return fail("ftol_rel and xtol_rel cannot both be 0 (SLSQP would never stop)");
  }
  if (!(constraint_tolerance >= 0.0) || !std::isfinite(constraint_tolerance)) {
    return fail("constraint_tolerance must be a finite number >= 0");
  }
  if (!(unbounded_objective < 0.0)) return fail("unbounded_objective must be negative");
  if (!(active_tolerance > 0.0) || !std::isfinite(active_tolerance)) {
    return fail("active_tolerance must be a finite number > 0");
  }
  std::string reason;
  nlopt::algorithm algorithm = nlopt::LD_SLSQP;
  if (!qp_internal::NloptAlgorithmOf(nlopt_options, &algorithm, &reason) ||
      !qp_internal::ApplyNloptOptions(nlopt_options, nullptr, &reason)) {
    return fail(reason);
  }
  return true;
}

NloptOptions ReadNloptOptions(ConfigReader& r) {
  r.SetSchemaSection(r.path() + "[nlopt]");
  NloptOptions o;
  o.nlopt_options = qp_internal::ReadPassThroughOptions(
      r, "nlopt_options", "NLopt's algorithm (LD_SLSQP, LN_COBYLA) and stopping "
      "criteria by name (name: value), applied last");
  r.RequireValid(o);
  return o;
}

}  // namespace trajlab
