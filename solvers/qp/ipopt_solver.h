// The `ipopt` QP backend: Ipopt 3.11 (interior point, MUMPS) through its TNLP interface with the
// exact constant Hessian P and constant Jacobian A. Ipopt's headers stay in the .cc file.
// Details, option and status mapping: docs/qp_backends.md.
#pragma once

#include <memory>
#include <string>

#include "solvers/qp/ipopt_options.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

// Capabilities: equalities, inequalities, sparse, no size limit, duals, no warm start, and
// NOT thread-safe (sequential MUMPS keeps global state); calls are serialised process-wide.
std::unique_ptr<QpSolver> MakeIpoptSolver(const IpoptOptions& options = {});

}  // namespace trajlab
