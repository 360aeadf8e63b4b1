// The options of the `ipopt` QP backend (ipopt_solver.h) and their config reader: the keys of
// qp[ipopt] in docs/configs.md, the option mapping in docs/qp_backends.md. No Ipopt header here.
#pragma once

#include <map>
#include <string>

namespace trajlab {

class ConfigReader;

struct IpoptOptions {
  // Ipopt's tol, dual_inf_tol, constr_viol_tol and compl_inf_tol are set to
  // tolerance_factor × eps_abs (eps_rel when eps_abs = 0), so that Ipopt's own test is
  // stricter than trajlab's re-check (dimensionless, in (0, 1]).
  double tolerance_factor = 0.01;
  // Ipopt's acceptable_* tolerances are acceptable_factor × the tolerances above (≥ 1).
  double acceptable_factor = 100.0;
  // Barrier-parameter update: "monotone" (Fiacco–McCormick) or "adaptive".
  std::string mu_strategy = "monotone";
  // Ipopt's print_level when QpSettings::verbose is set (0..12); 0 (silent) otherwise.
  int verbose_print_level = 5;
  // Ipopt's own options by name (config key ipopt_options; docs/qp_backends.md), applied after
  // the settings above and QpSettings' so that they win, e.g. {"mu_strategy": "adaptive",
  // "max_iter": "50"}. IsValid checks every name, type and range against Ipopt's own option
  // registry.
  std::map<std::string, std::string> ipopt_options;

  bool IsValid(std::string* why) const;
};

// Reads the qp[ipopt] keys from `reader` (the `qp` section), then RequireValid.
IpoptOptions ReadIpoptOptions(ConfigReader& reader);

}  // namespace trajlab
