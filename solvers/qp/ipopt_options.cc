#include "solvers/qp/ipopt_options.h"

#include <cmath>

#include "core/config/config_reader.h"
#include "solvers/qp/internal/pass_through_options.h"
#include "solvers/qp/internal/ipopt_pass_through.h"

namespace trajlab {

bool IpoptOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (!(tolerance_factor > 0.0 && tolerance_factor <= 1.0)) {
    return fail("tolerance_factor must be in (0, 1]");
  }
  if (!(acceptable_factor >= 1.0) || !std::isfinite(acceptable_factor)) {
    return fail("acceptable_factor must be a finite number >= 1");
  }
  if (mu_strategy != "monotone" && mu_strategy != "adaptive") {
    return fail("mu_strategy must be \"monotone\" or \"adaptive\", not \"" + mu_strategy + "\"");
  }
  if (verbose_print_level < 0 || verbose_print_level > 12) {
    return fail("verbose_print_level must be in 0..12");
  }
  if (ipopt_options.empty()) return true;
  // A silent application only to consult Ipopt's registry (its options list checks ranges).
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app =
      new Ipopt::IpoptApplication(/*create_console_out=*/false);
  for (const auto& [name, text] : ipopt_options) {
    std::string reason;
    if (!qp_internal::SetIpoptOption(*app, name, text, &reason)) return fail(reason);
  }
  return true;
}

IpoptOptions ReadIpoptOptions(ConfigReader& r) {
  r.SetSchemaSection(r.path() + "[ipopt]");
  IpoptOptions o;
  o.ipopt_options = qp_internal::ReadPassThroughOptions(
      r, "ipopt_options", "Ipopt's own options by name (name: value), applied last; "
      "checked against Ipopt's option registry");
  r.RequireValid(o);
  return o;
}

}  // namespace trajlab
