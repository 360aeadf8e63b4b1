// The config keys admm and ipm share: the tolerances of their infeasibility certificates and
// the magnitude from which a bound counts as infinite (docs/qp.md, "Infeasibility").
#pragma once

#include "core/config/config_reader.h"

namespace trajlab {
namespace qp_internal {

// `Options` has eps_prim_inf, eps_dual_inf and infinity (AdmmOptions, IpmOptions).
template <typename Options>
void ReadCertificateKeys(ConfigReader& r, Options* o) {
  o->eps_prim_inf = r.Number("eps_prim_inf", o->eps_prim_inf, NumberRange::Positive(), "",
                             "tolerance of the primal infeasibility certificate");
  o->eps_dual_inf = r.Number("eps_dual_inf", o->eps_dual_inf, NumberRange::Positive(), "",
                             "tolerance of the dual infeasibility certificate");
  o->infinity = r.Number("infinity", o->infinity, NumberRange::Positive(), "",
                         "a bound of at least this magnitude counts as ±∞");
}

}  // namespace qp_internal
}  // namespace trajlab
