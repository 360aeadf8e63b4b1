// BriefReport / FullReport against the fields of a solved QP: every number printed parses back
// to the field it reports (to the printed precision), optional lines appear exactly when their
// field is set.
#include <cmath>
#include <sstream>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "solvers/qp/admm_solver.h"
#include "solvers/qp/qp_report.h"
#include "tests/qp/qp_test_support.h"

namespace trajlab {
namespace {

// min ½(x1² + x2²) − x1 − x2 s.t. x1 + x2 ≤ 1: optimum (½, ½), objective −¾.
QpSolution SolvedWithPolish() {
  const QpProblem p = testing_util::DenseQp(
      Eigen::Matrix2d::Identity(), Eigen::Vector2d(-1.0, -1.0), Eigen::RowVector2d(1.0, 1.0),
      Eigen::VectorXd::Constant(1, -INFINITY), Eigen::VectorXd::Constant(1, 1.0));
  AdmmOptions options;
  options.polish = true;
  return AdmmSolver(options).Solve(p, QpSettings{});
}

// The text after "key" up to the end of its line.
std::string ValueOf(const std::string& report, const std::string& key) {
  const std::size_t at = report.find(key);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + key.size();
  return report.substr(begin, report.find('\n', begin) - begin);
}

TEST(QpReport, FullReportLinesCarryTheSolutionsFields) {
  const QpSolution s = SolvedWithPolish();
  ASSERT_EQ(s.status, Status::kSuccess) << s.message;
  ASSERT_TRUE(s.polish_attempted);
  EXPECT_NEAR(s.objective, -0.75, 1e-6);  // the problem's known optimum

  const std::string report = FullReport(s);
  EXPECT_EQ(ValueOf(report, "backend:    "), "admm");
  EXPECT_EQ(ValueOf(report, "status:     "), "success");
  EXPECT_EQ(report.find("message:"), std::string::npos) << report;  // empty message: no line
  EXPECT_NEAR(std::stod(ValueOf(report, "objective:  ")), s.objective, 1e-9);
  auto within_3_digits = [](double printed, double field) {
    return std::abs(printed - field) <= 5e-3 * std::abs(field) + 1e-300;
  };
  EXPECT_TRUE(within_3_digits(std::stod(ValueOf(report, "r_p:        ")), s.residuals.primal));
  EXPECT_TRUE(within_3_digits(std::stod(ValueOf(report, "r_d:        ")), s.residuals.dual));
  EXPECT_TRUE(within_3_digits(std::stod(ValueOf(report, "gap:        ")), s.residuals.gap));
  EXPECT_EQ(std::stoi(ValueOf(report, "iterations: ")), s.iterations);
  const std::string time = ValueOf(report, "time:       ");
  ASSERT_GE(time.size(), 3u);
  EXPECT_EQ(time.substr(time.size() - 3), " ms");
  EXPECT_NEAR(std::stod(time), s.solve_time_s * 1e3, 5e-4 * s.solve_time_s * 1e3 + 1e-12);
  EXPECT_EQ(ValueOf(report, "polish:     "), s.polish_report);
  EXPECT_EQ(report.back(), '\n');
}

TEST(QpReport, FullReportShowsTheMessageAndNoPolishWhenNotRun) {
  QpSolution s;
  s.status = Status::kIterationLimit;
  s.backend = "ipm";
  s.message = "ipm: iteration limit of 3 reached";
  s.iterations = 3;
  const std::string report = FullReport(s);
  EXPECT_EQ(ValueOf(report, "status:     "), "iteration_limit");
  EXPECT_EQ(ValueOf(report, "message:    "), s.message);
  EXPECT_EQ(report.find("polish:"), std::string::npos) << report;
}

TEST(QpReport, BriefReportIsOneLineWithTheSameFields) {
  const QpSolution s = SolvedWithPolish();
  ASSERT_EQ(s.status, Status::kSuccess) << s.message;
  const std::string brief = BriefReport(s);
  EXPECT_EQ(brief.find('\n'), std::string::npos) << brief;
  ASSERT_GT(s.iterations, 1);  // admm checks termination every 5 iterations
  EXPECT_EQ(brief.rfind("admm: success, " + std::to_string(s.iterations) + " iterations", 0), 0u)
      << brief;
  EXPECT_NEAR(std::stod(ValueOf(brief, "objective ")), s.objective, 1e-9);
  EXPECT_NE(brief.find(s.polished ? "polish accepted" : "polish rejected"), std::string::npos)
      << brief;

  QpSolution failed;
  failed.status = Status::kInfeasible;
  failed.backend = "admm";
  failed.message = "admm: primal infeasibility certificate at iteration 25";
  const std::string line = BriefReport(failed);
  EXPECT_EQ(line.rfind("admm: infeasible, 0 iterations", 0), 0u) << line;
  EXPECT_EQ(line.substr(line.size() - failed.message.size()), failed.message);
  EXPECT_EQ(line.find("polish"), std::string::npos) << line;
}

}  // namespace
}  // namespace trajlab
