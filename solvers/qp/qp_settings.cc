#include "solvers/qp/qp_settings.h"

#include <cmath>

#include "core/config/config_reader.h"

namespace trajlab {

bool QpSettings::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (!(eps_abs >= 0.0) || !std::isfinite(eps_abs)) return fail("eps_abs must be >= 0");
  if (!(eps_rel >= 0.0) || !std::isfinite(eps_rel)) return fail("eps_rel must be >= 0");
  if (eps_abs == 0.0 && eps_rel == 0.0) return fail("eps_abs and eps_rel cannot both be 0");
  if (max_iter <= 0) return fail("max_iter must be positive");
  if (!(time_limit >= 0.0)) return fail("time_limit must be >= 0 seconds (0 = none)");
  return true;
}

QpSettings ReadQpSettings(ConfigReader& r) {
  QpSettings s;
  s.eps_abs = r.Number("eps_abs", s.eps_abs, NumberRange::NonNegative(), "",
                       "absolute tolerance of the primal and dual residuals");
  s.eps_rel = r.Number("eps_rel", s.eps_rel, NumberRange::NonNegative(), "",
                       "relative tolerance (scaled by the problem's magnitudes)");
  s.max_iter = r.Integer("max_iter", s.max_iter, 1, 100000000,
                         "iteration limit (backend's own unit)");
  s.time_limit = r.Number("time_limit", s.time_limit, NumberRange::NonNegative(), "s",
                          "wall-time limit of one solve (0 = none)");
  s.verbose = r.Bool("verbose", s.verbose, "let the backend print its log");
  s.warm_start = r.Bool("warm_start", s.warm_start,
                        "use a warm start when one is given (the pipeline gives none)");
  r.RequireValid(s);
  return s;
}

}  // namespace trajlab
