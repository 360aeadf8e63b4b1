// The options of backend `kkt` (kkt_solver.h) and their config reader: the keys of qp[kkt]
// in docs/configs.md.
#pragma once

#include <string>

namespace trajlab {

class ConfigReader;

struct KktSolverOptions {
  int equilibration_iterations = 20;    // Ruiz passes on K (0 = no scaling)
  double regularization = 1e-8;         // δ of the fallback factorisation (step 4), relative
                                        // to the equilibrated K (entries ≤ 1)
  int max_refinement_steps = 30;        // iterative-refinement steps after the first solve
  double refinement_tolerance = 2e-16;  // converged when a refinement step changes z by at
                                        // most this fraction of ‖z‖∞ (~ double precision)
  double stagnation_tolerance = 1e-10;  // ... or when the corrections stop contracting (the
                                        // floor of the long-double residual) below this
                                        // fraction of ‖z‖∞

  bool IsValid(std::string* why) const;
};
// Reads the qp[kkt] keys from `reader` (the `qp` section), then RequireValid.
KktSolverOptions ReadKktSolverOptions(ConfigReader& reader);

}  // namespace trajlab
