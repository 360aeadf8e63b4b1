// The options of the `nlopt` QP backend (nlopt_solver.h) and their config reader: the keys of
// qp[nlopt] in docs/configs.md, the method in docs/qp_backends.md. No NLopt header here.
#pragma once

#include <map>
#include <string>

namespace trajlab {

class ConfigReader;

struct NloptOptions {
  // Largest problem accepted; beyond it Solve() answers kUnsupported (variables, 1..2000).
  int max_variables = 200;
  // SLSQP stops when an iteration changes f by less than ftol_rel·|f| or every x_j by less
  // than xtol_rel·|x_j| (dimensionless; 0 disables that test, not both).
  double ftol_rel = 1e-14;
  double xtol_rel = 1e-12;
  // Violation up to which NLopt counts a constraint as satisfied (units of the row).
  double constraint_tolerance = 1e-10;
  // A feasible objective value below this ends the solve as kUnbounded (objective units).
  double unbounded_objective = -1e20;
  // A row counts as active for the dual estimate when it is within
  // active_tolerance·(1 + |bound|) of a bound (units of the row).
  double active_tolerance = 1e-7;
  // NLopt's own settings by name (config key nlopt_options; docs/qp_backends.md), applied
  // after the ones above and QpSettings' so that they win: "algorithm" (LD_SLSQP, the default,
  // or LN_COBYLA) and ftol_rel, ftol_abs, xtol_rel, xtol_abs, maxeval, maxtime, initial_step,
  // population. IsValid checks names, values and the algorithm.
  std::map<std::string, std::string> nlopt_options;

  bool IsValid(std::string* why) const;
};

// Reads the qp[nlopt] keys from `reader` (the `qp` section), then RequireValid.
NloptOptions ReadNloptOptions(ConfigReader& reader);

}  // namespace trajlab
