// The settings every QP backend shares (tolerances, limits, verbosity, warm start) and their
// config reader: the keys of the `qp` section in docs/configs.md.
#pragma once

#include <string>

#include <Eigen/Core>

#include "core/deadline.h"

namespace trajlab {

class ConfigReader;

// Settings shared by every backend; each backend maps them onto its own options.
struct QpSettings {
  double eps_abs = 1e-6;     // absolute tolerance on primal and dual residuals
  double eps_rel = 1e-6;     // relative tolerance (scaled by the problem's magnitudes)
  int max_iter = 10000;      // iteration limit (outer iterations for iterative backends)
  double time_limit = 0.0;   // seconds; 0 means no limit
  bool verbose = false;      // let the backend print its own log
  bool warm_start = false;   // use x0 / y0 when given
  Eigen::VectorXd x0;        // optional primal warm start (size n)
  Eigen::VectorXd y0;        // optional dual warm start (size m)
  // An end point set by the caller, not a config key (the pipeline's plan.time_limit):
  // QpSolver::Solve gives the backend min(time_limit, the time remaining) as its limit and
  // answers kTimeLimit without solving once it has passed. Default: none.
  Deadline deadline;

  // Returns false and says why when a value is out of range.
  bool IsValid(std::string* why) const;
};

// Reads the shared keys of the `qp` section from `reader`, then RequireValid. The backend's
// own keys are read by its factory (qp_registry.h) from the same reader.
QpSettings ReadQpSettings(ConfigReader& reader);

}  // namespace trajlab
