// Ceres' own Solver::Options fields set by name from a config (qp: {type: ceres,
// ceres_options: {...}}; docs/qp_backends.md, "ceres"). Private to the ceres backend: it
// includes Ceres.
#pragma once

#include <map>
#include <string>

#include <ceres/solver.h>

namespace trajlab {
namespace qp_internal {

// Sets the named fields of `options`: linear_solver_type, trust_region_strategy_type,
// dogleg_type, logging_type (Ceres' enum names, e.g. DENSE_QR, DOGLEG,
// PER_MINIMIZER_ITERATION), function_tolerance,
// gradient_tolerance, parameter_tolerance (numbers ≥ 0), initial_trust_region_radius,
// max_trust_region_radius (> 0), num_threads (≥ 1), max_consecutive_nonmonotonic_steps (≥ 0),
// use_nonmonotonic_steps, minimizer_progress_to_stdout (true / false). Then asks Ceres'
// Solver::Options::IsValid. False with a message naming the field otherwise.
bool ApplyCeresOptions(const std::map<std::string, std::string>& entries,
                       ceres::Solver::Options* options, std::string* why);

}  // namespace qp_internal
}  // namespace trajlab
