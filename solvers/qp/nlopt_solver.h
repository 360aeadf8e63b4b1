// The `nlopt` QP backend: NLopt's SLSQP (LD_SLSQP, Kraft's sequential least-squares QP) with
// the analytic objective gradient and the rows of A as vector-valued linear constraints. SLSQP
// is dense (O(n²) memory, O(n³) per iteration), hence the declared size limit. NLopt returns no
// multipliers: y is estimated afterwards (docs/qp_backends.md, "nlopt").
#pragma once

#include <memory>
#include <string>

#include "solvers/qp/nlopt_options.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

// Capabilities: equalities, inequalities, dense (sparse = false), max_variables as above,
// duals (least-squares estimates), no warm start beyond x0 as starting point, thread-safe
// (one nlopt_opt per call).
std::unique_ptr<QpSolver> MakeNloptSolver(const NloptOptions& options = {});

}  // namespace trajlab
