// The options of the `ceres` QP backend (ceres_solver.h) and their config reader: the keys of
// qp[ceres] in docs/configs.md, the method in docs/qp_backends.md. No Ceres header here.
#pragma once

#include <map>
#include <string>

namespace trajlab {

class ConfigReader;

struct CeresOptions {
  // Augmented-Lagrangian penalty ρ: initial value, growth factor when the constraint violation
  // did not shrink to sufficient_decrease × its previous value, and cap (objective units per
  // squared row unit).
  double initial_penalty = 10.0;
  double penalty_growth = 10.0;        // > 1
  double max_penalty = 1e8;            // ≥ initial_penalty
  double sufficient_decrease = 0.25;   // in (0, 1)
  // Outer (multiplier-update) iterations; the effective limit is also ≤ QpSettings::max_iter.
  int max_outer_iterations = 300;
  // Ceres Levenberg–Marquardt iterations per outer iteration.
  int max_inner_iterations = 100;
  // Proximal weight σ used when P is singular or nearly so, relative to max(1, max_j P_jj).
  double proximal_weight = 1e-3;
  // P counts as safely positive definite when its smallest Cholesky pivot² is at least
  // pd_threshold × its largest (dimensionless).
  double pd_threshold = 1e-10;
  // Relative tolerance of the primal/dual infeasibility certificates built from successive
  // multiplier and iterate differences (OSQP's tests, dimensionless).
  double certificate_tolerance = 1e-6;
  // Ceres' dense QR up to this many variables, sparse normal Cholesky (SuiteSparse) beyond.
  // Default 0 = always sparse: it reached the same answers on every test problem and was 30×
  // faster on a 150-variable box QP.
  int dense_max_variables = 0;
  // Ceres' own Solver::Options fields by name (config key ceres_options; docs/qp_backends.md),
  // applied after the settings above so that they win, e.g. {"linear_solver_type":
  // "DENSE_QR"}. IsValid checks names and values, then asks Ceres' Solver::Options::IsValid.
  std::map<std::string, std::string> ceres_options;

  bool IsValid(std::string* why) const;
};

// Reads the qp[ceres] keys from `reader` (the `qp` section), then RequireValid.
CeresOptions ReadCeresOptions(ConfigReader& reader);

}  // namespace trajlab
