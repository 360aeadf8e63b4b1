#include "solvers/qp/qp_registry.h"

#include <memory>

#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ceres_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/ipopt_solver.h"
#include "solvers/qp/kkt_solver.h"
#include "solvers/qp/nlopt_solver.h"

namespace trajlab {

const Registry<QpSolver>& QpSolverRegistry() {
  static const Registry<QpSolver> registry(
      "QP backend", {
                        {"admm", [] { return std::make_unique<AdmmSolver>(); }},
                        {"ipm", [] { return std::make_unique<IpmSolver>(); }},
                        {"ipopt", [] { return MakeIpoptSolver(); }},
                        {"nlopt", [] { return MakeNloptSolver(); }},
                        {"ceres", [] { return MakeCeresSolver(); }},
                        {"kkt", [] { return std::make_unique<KktSolver>(); }},
                    });
  return registry;
}

}  // namespace trajlab
