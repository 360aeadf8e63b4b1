#include "solvers/qp/qp_registry.h"

#include <memory>

#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ceres_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/ipopt_solver.h"
#include "solvers/qp/kkt_solver.h"
#include "solvers/qp/nlopt_solver.h"

namespace trajlab {

// Each factory reads its backend's own keys (the reader beside its Options struct).
Registry<QpSolver>& QpSolverRegistry() {
  static Registry<QpSolver> registry(
      "QP backend",
      {
          {"admm", "trajlab's OSQP-style ADMM (docs/qp.md)",
           [](ConfigReader& r) { return std::make_unique<AdmmSolver>(ReadAdmmOptions(r)); }},
          {"ipm", "trajlab's primal-dual interior point (docs/qp_ipm.md)",
           [](ConfigReader& r) { return std::make_unique<IpmSolver>(ReadIpmOptions(r)); }},
          {"ipopt", "Ipopt interior point (docs/qp_backends.md)",
           [](ConfigReader& r) { return MakeIpoptSolver(ReadIpoptOptions(r)); }},
          {"nlopt", "NLopt SLSQP (docs/qp_backends.md)",
           [](ConfigReader& r) { return MakeNloptSolver(ReadNloptOptions(r)); }},
          {"ceres", "Ceres augmented Lagrangian (docs/qp_backends.md)",
           [](ConfigReader& r) { return MakeCeresSolver(ReadCeresOptions(r)); }},
          {"kkt", "direct KKT solve, equality-only QPs (docs/trajectories.md)",
           [](ConfigReader& r) { return std::make_unique<KktSolver>(ReadKktSolverOptions(r)); }},
      });
  return registry;
}

}  // namespace trajlab
