#include "solvers/qp/kkt_options.h"

#include <cmath>

#include "core/config/config_reader.h"

namespace trajlab {

bool KktSolverOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (equilibration_iterations < 0) return fail("equilibration_iterations must be >= 0");
  if (!(regularization > 0.0) || !(regularization < 1.0)) {
    return fail("regularization must be in (0, 1)");
  }
  if (max_refinement_steps < 0) return fail("max_refinement_steps must be >= 0");
  if (!(refinement_tolerance > 0.0) || !std::isfinite(refinement_tolerance)) {
    return fail("refinement_tolerance must be > 0");
  }
  if (!(stagnation_tolerance >= refinement_tolerance) || !(stagnation_tolerance < 1.0)) {
    return fail("stagnation_tolerance must be in [refinement_tolerance, 1)");
  }
  return true;
}

KktSolverOptions ReadKktSolverOptions(ConfigReader& r) {
  r.SetSchemaSection(r.path() + "[kkt]");
  KktSolverOptions o;
  o.equilibration_iterations = r.Integer("equilibration_iterations", o.equilibration_iterations,
                                         0, 1000, "Ruiz passes on the KKT matrix (0 = none)");
  o.regularization = r.Number("regularization", o.regularization, NumberRange::Positive(), "",
                              "δ of the fallback factorisation");
  o.max_refinement_steps = r.Integer("max_refinement_steps", o.max_refinement_steps, 0, 100000,
                                     "iterative-refinement steps");
  o.refinement_tolerance = r.Number("refinement_tolerance", o.refinement_tolerance,
                                    NumberRange::Positive(), "",
                                    "refinement converged below this fraction of ‖z‖∞");
  o.stagnation_tolerance = r.Number("stagnation_tolerance", o.stagnation_tolerance,
                                    NumberRange::Positive(), "",
                                    "... or when corrections stagnate below this");
  r.RequireValid(o);
  return o;
}

}  // namespace trajlab
