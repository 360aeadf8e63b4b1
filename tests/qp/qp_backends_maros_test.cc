// ipopt, ipm, nlopt and ceres on the eight bundled Maros–Mészáros problems against the published
// optima (Maros & Mészáros 1997 report, column opt_pdf_1997 of optimal_values.csv). The
// tolerances per backend are the ones documented in docs/qp_backends.md.
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "solvers/qp/qps_reader.h"
#include "tests/qp/qp_backends_test_util.h"
#include "tests/qp/qp_test_support.h"

namespace trajlab {
namespace {

const std::string kDir = std::string(TRAJLAB_TEST_DATA_DIR) + "/maros_meszaros/";

using testing_util::PublishedMarosOptima;

// Documented accuracy (docs/qp_backends.md), the same for the four backends on this set at
// eps_abs = eps_rel = 1e-7: objective within 1e-5·|published| (1e-7 absolute for optima near
// 0: HS51, TAME), trajlab's r_p and r_d ≤ 1e-5.
constexpr double kRelativeObjective = 1e-5;
constexpr double kAbsoluteObjective = 1e-7;
constexpr double kResidual = 1e-5;

using Case = std::tuple<std::string, std::string>;  // backend, problem

class BackendsOnMarosMeszaros : public testing::TestWithParam<Case> {};

TEST_P(BackendsOnMarosMeszaros, ReachesPublishedOptimum) {
  const auto& [backend_name, problem_name] = GetParam();
  const std::map<std::string, double> optima = PublishedMarosOptima();
  ASSERT_EQ(optima.size(), 8u);
  ASSERT_TRUE(optima.count(problem_name));
  const double published = optima.at(problem_name);

  QpsModel model;
  std::string error;
  ASSERT_TRUE(ReadQpsFile(kDir + problem_name + ".QPS", {}, &model, &error)) << error;

  std::unique_ptr<QpSolver> solver;
  for (const testing_util::BackendUnderTest& b : testing_util::Backends()) {
    if (b.name == backend_name) solver = b.make();
  }
  ASSERT_NE(solver, nullptr);
  QpSettings settings;
  settings.eps_abs = 1e-7;
  settings.eps_rel = 1e-7;
  const QpSolution s = solver->Solve(model.problem, settings);
  const double tolerance =
      testing_util::MarosObjectiveTolerance(published, kRelativeObjective, kAbsoluteObjective);
  // Known exception since success includes the duality gap (issue 15, docs/qp_backends.md):
  // ceres' least-squares subproblems stop at |Δcost|/cost ≈ 1e-16, so on QAFIRO its
  // multipliers never get the gap below ≈ 4e-6 (tolerance 1e-7 + 1e-7·3.18 ≈ 4.2e-7) and the
  // outer loop ends at its limit; x is still at the optimum. Fails once ceres succeeds here.
  if (backend_name == "ceres" && problem_name == "QAFIRO") {
    EXPECT_NE(s.status, Status::kSuccess);
    EXPECT_GT(s.residuals.gap, 1e-6);
    EXPECT_NEAR(s.objective, published, tolerance);
    EXPECT_LE(s.residuals.primal, kResidual);
    return;
  }
  ASSERT_EQ(s.status, Status::kSuccess) << s.message;
  EXPECT_NEAR(s.objective, published, tolerance);
  EXPECT_LE(s.residuals.primal, kResidual);
  EXPECT_LE(s.residuals.dual, kResidual);
  // Recorded for docs/qp_backends.md (--gtest_output=json:FILE lists them per case).
  RecordProperty("iterations", s.iterations);
  auto scientific = [](double value) {
    std::ostringstream os;
    os.precision(2);
    os << std::scientific << value;
    return os.str();
  };
  RecordProperty("objective_error", scientific(std::abs(s.objective - published)));
  RecordProperty("r_p", scientific(s.residuals.primal));
  RecordProperty("r_d", scientific(s.residuals.dual));
}

std::string CaseName(const testing::TestParamInfo<Case>& info) {
  return std::get<0>(info.param) + "_" + std::get<1>(info.param);
}

INSTANTIATE_TEST_SUITE_P(
    Bundled, BackendsOnMarosMeszaros,
    testing::Combine(testing::Values("ipopt", "ipm", "nlopt", "ceres"),
                     testing::Values("GENHS28", "HS21", "HS35", "HS51", "HS76", "QAFIRO",
                                     "QPTEST", "TAME")),
    CaseName);

}  // namespace
}  // namespace trajlab
