// Shared pieces of the ipopt / nlopt / ceres backend tests: building small QPs from dense
// data and the list of backends with the accuracy each documents (docs/qp_backends.md).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solvers/qp/qp_solver.h"
#include "tests/qp/qp_test_support.h"

namespace trajlab {
namespace testing_util {

struct BackendUnderTest {
  std::string name;
  std::function<std::unique_ptr<QpSolver>()> make;
  double x_tolerance;  // documented accuracy of x on small well-conditioned QPs (∞-norm)
};

std::vector<BackendUnderTest> Backends();

// The settings every small-QP test uses (eps_abs = eps_rel = 1e-7).
QpSettings TightSettings();

}  // namespace testing_util
}  // namespace trajlab
