// admm on the eight bundled Maros–Mészáros problems against the published optima
// (Maros & Mészáros 1997 report, column opt_pdf_1997 of optimal_values.csv).
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "solvers/qp/admm_solver.h"
#include "solvers/qp/qps_reader.h"
#include "tests/qp/qp_test_support.h"

namespace trajlab {
namespace {

const std::string kDir = std::string(TRAJLAB_TEST_DATA_DIR) + "/maros_meszaros/";

using testing_util::PublishedMarosOptima;

// (problem, variable_scaling): the default rows-only equilibration and the paper's full Ruiz.
class MarosMeszarosTest : public testing::TestWithParam<std::tuple<std::string, bool>> {};

TEST_P(MarosMeszarosTest, AdmmReachesPublishedOptimum) {
  const std::string name = std::get<0>(GetParam());
  const std::map<std::string, double> optima = PublishedMarosOptima();
  ASSERT_EQ(optima.size(), 8u);
  ASSERT_TRUE(optima.count(name));
  const double published = optima.at(name);

  QpsModel model;
  std::string error;
  ASSERT_TRUE(ReadQpsFile(kDir + name + ".QPS", {}, &model, &error)) << error;

  QpSettings settings;
  settings.eps_abs = 1e-6;
  settings.eps_rel = 1e-6;
  settings.max_iter = 100000;
  AdmmOptions options;
  options.polish = true;
  options.variable_scaling = std::get<1>(GetParam());
  const QpSolution solution = AdmmSolver(options).Solve(model.problem, settings);
  ASSERT_EQ(solution.status, Status::kSuccess) << solution.message;
  const double tolerance = testing_util::MarosObjectiveTolerance(published, 1e-5, 1e-7);
  EXPECT_NEAR(solution.objective, published, tolerance) << name;
  EXPECT_LE(solution.residuals.primal, 1e-5);
  EXPECT_LE(solution.residuals.dual, 1e-5);
  RecordProperty("iterations", solution.iterations);
}

INSTANTIATE_TEST_SUITE_P(Bundled, MarosMeszarosTest,
                         testing::Combine(testing::Values("GENHS28", "HS21", "HS35", "HS51",
                                                          "HS76", "QAFIRO", "QPTEST", "TAME"),
                                          testing::Bool()));

}  // namespace
}  // namespace trajlab
