// The QP backends by registered name ("admm", "kkt", ...): an explicit table (core/registry.h)
// so that a static library cannot silently drop a backend, and an unknown name lists the
// available ones.
#pragma once

#include "core/registry.h"
#include "solvers/qp/qp_solver.h"

namespace trajlab {

// Every backend built into this binary. Each entry's factory reads the backend's own keys
// (qp[admm], qp[ipm], ...) through the reader beside its Options struct (admm_options.h, ...);
// the shared QpSettings are read by ReadQpSettings (qp_settings.h).
Registry<QpSolver>& QpSolverRegistry();

}  // namespace trajlab
