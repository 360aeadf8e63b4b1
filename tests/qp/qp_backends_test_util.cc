#include "tests/qp/qp_backends_test_util.h"

#include "solvers/qp/ceres_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/ipopt_solver.h"
#include "solvers/qp/nlopt_solver.h"

namespace trajlab {
namespace testing_util {

std::vector<BackendUnderTest> Backends() {
  return {
      {"ipopt", [] { return MakeIpoptSolver(); }, 1e-6},
      {"ipm", [] { return std::make_unique<IpmSolver>(); }, 1e-6},
      {"nlopt", [] { return MakeNloptSolver(); }, 1e-6},
      {"ceres", [] { return MakeCeresSolver(); }, 1e-6},
  };
}

QpSettings TightSettings() {
  QpSettings settings;
  settings.eps_abs = 1e-7;
  settings.eps_rel = 1e-7;
  return settings;
}

}  // namespace testing_util
}  // namespace trajlab
