// NLopt's own settings by name from a config (qp: {type: nlopt, nlopt_options: {...}}): the
// algorithm and NLopt's stopping criteria and parameters that trajlab can pass through
// (docs/qp_backends.md, "nlopt"). Private to the nlopt backend: it includes NLopt.
#pragma once

#include <map>
#include <string>

#include <nlopt.hpp>

namespace trajlab {
namespace qp_internal {

// The algorithm of options["algorithm"] (NLopt's name, e.g. "LN_COBYLA"; LD_SLSQP when
// absent). Only algorithms that take bounds, equality and inequality constraints at once are
// accepted (LD_SLSQP, LN_COBYLA); false with a message naming the value otherwise.
bool NloptAlgorithmOf(const std::map<std::string, std::string>& options,
                      nlopt::algorithm* algorithm, std::string* why);

// Every other entry: ftol_rel, ftol_abs, xtol_rel, xtol_abs, maxtime (numbers ≥ 0),
// initial_step (> 0), maxeval (an integer ≥ 1), population (an integer ≥ 0). Not stopval:
// the backend uses it to detect an unbounded objective (NloptOptions::unbounded_objective).
// Sets them on `opt`, or only checks them when `opt` is nullptr; false with a message naming
// the entry when a name is unknown or a value does not parse or is out of range.
bool ApplyNloptOptions(const std::map<std::string, std::string>& options, nlopt::opt* opt,
                       std::string* why);

}  // namespace qp_internal
}  // namespace trajlab
