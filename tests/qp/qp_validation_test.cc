// Bad inputs of every kind reach no backend: Solve() answers kInvalidInput with a message
// saying what is wrong. Also the residual definitions against hand computation.
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "solvers/qp/admm_solver.h"
#include "tests/qp/qp_test_support.h"

namespace trajlab {
namespace {

using testing_util::Sparse;

// min ½(x1² + x2²) − x1 subject to 0 ≤ x1 + x2 ≤ 1, x2 = 0.25.
QpProblem Good() {
  QpProblem p;
  p.P = Sparse(Eigen::Matrix2d::Identity());
  p.q = Eigen::Vector2d(-1.0, 0.0);
  Eigen::MatrixXd A(2, 2);
  A << 1, 1, 0, 1;
  p.A = Sparse(A);
  p.l = Eigen::Vector2d(0.0, 0.25);
  p.u = Eigen::Vector2d(1.0, 0.25);
  return p;
}

struct BadCase {
  std::string what;
  std::function<void(QpProblem*)> mutate;
  std::string expected;  // substring of the message
};

TEST(QpValidationTest, EveryKindOfBadInputIsInvalidInputWithTheReason) {
  const std::vector<BadCase> cases = {
      {"q too short", [](QpProblem* p) { p->q.resize(1); p->q << 1; }, "P is 2x2 but q has 1"},
      {"A columns", [](QpProblem* p) { p->A = Sparse(Eigen::MatrixXd::Ones(2, 3)); },
       "A has 3 columns but there are 2 variables"},
      {"l size", [](QpProblem* p) { p->l.resize(3); p->l.setZero(); },
       "A has 2 rows but l has 3"},
      {"u size", [](QpProblem* p) { p->u.resize(1); p->u << 1; }, "and u has 1"},
      {"NaN in P", [](QpProblem* p) { p->P.coeffRef(1, 1) = NAN; }, "P(1, 1) = nan is not finite"},
      {"Inf in P", [](QpProblem* p) { p->P.coeffRef(0, 0) = INFINITY; }, "P(0, 0) = inf"},
      {"NaN in q", [](QpProblem* p) { p->q[1] = NAN; }, "q[1] = nan is not finite"},
      {"NaN in A", [](QpProblem* p) { p->A.coeffRef(0, 1) = NAN; }, "A(0, 1) = nan is not finite"},
      {"Inf in A", [](QpProblem* p) { p->A.coeffRef(1, 1) = -INFINITY; }, "A(1, 1) = -inf"},
      {"NaN in c", [](QpProblem* p) { p->c = NAN; }, "constant c is not finite"},
      {"l > u", [](QpProblem* p) { p->l[0] = 2.0; }, "row 0 has l = 2 > u = 1"},
      {"NaN in l", [](QpProblem* p) { p->l[1] = NAN; }, "bound of row 1 is NaN"},
      {"NaN in u", [](QpProblem* p) { p->u[0] = NAN; }, "bound of row 0 is NaN"},
      {"empty range", [](QpProblem* p) { p->l[0] = p->u[0] = INFINITY; }, "empty range"},
      {"non-symmetric P",
       [](QpProblem* p) {
         Eigen::Matrix2d P;
         P << 2, 1, 0.5, 2;
         p->P = Sparse(P);
       },
       "P is not symmetric: P(1, 0) = 0.5 but P(0, 1) = 1"},
      {"lower triangle only",
       [](QpProblem* p) {
         Eigen::Matrix2d P;
         P << 2, 0, 1, 2;
         p->P = Sparse(P);
       },
       "P is not symmetric"},
  };
  const AdmmSolver solver;
  for (const BadCase& c : cases) {
    QpProblem p = Good();
    c.mutate(&p);
    EXPECT_NE(ValidateQpProblem(p), "") << c.what;
    const QpSolution s = solver.Solve(p, QpSettings{});
    EXPECT_EQ(s.status, Status::kInvalidInput) << c.what;
    EXPECT_NE(s.message.find(c.expected), std::string::npos)
        << c.what << ": got \"" << s.message << "\"";
    EXPECT_EQ(s.message.rfind("QP problem: ", 0), 0u) << s.message;
  }
}

TEST(QpValidationTest, BadSettingsAreInvalidInput) {
  const std::vector<std::pair<std::function<void(QpSettings*)>, std::string>> cases = {
      {[](QpSettings* s) { s->eps_abs = -1.0; }, "eps_abs"},
      {[](QpSettings* s) { s->eps_rel = NAN; }, "eps_rel"},
      {[](QpSettings* s) { s->eps_abs = s->eps_rel = 0.0; }, "cannot both be 0"},
      {[](QpSettings* s) { s->max_iter = 0; }, "max_iter"},
      {[](QpSettings* s) { s->time_limit = -1.0; }, "time_limit"},
      {[](QpSettings* s) {
         s->warm_start = true;
         s->x0 = Eigen::Vector3d::Zero();
       },
       "x0 has the wrong size"},
      {[](QpSettings* s) {
         s->warm_start = true;
         s->y0 = Eigen::VectorXd::Zero(5);
       },
       "y0 has the wrong size"},
  };
  for (const auto& [mutate, expected] : cases) {
    QpSettings settings;
    mutate(&settings);
    const QpSolution s = AdmmSolver().Solve(Good(), settings);
    EXPECT_EQ(s.status, Status::kInvalidInput);
    EXPECT_NE(s.message.find(expected), std::string::npos) << s.message;
  }
}

TEST(QpValidationTest, FullSymmetricPIsAcceptedAndEqualsItsUpperTriangle) {
  QpProblem full = Good();
  Eigen::Matrix2d P;
  P << 2, 0.5, 0.5, 1;
  full.P = Sparse(P);
  QpProblem upper = full;
  upper.P = Sparse(P.triangularView<Eigen::Upper>());
  EXPECT_EQ(ValidateQpProblem(full), "");
  EXPECT_FALSE(IsUpperTriangular(full.P));
  EXPECT_TRUE(IsUpperTriangular(upper.P));
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-9;
  const QpSolution a = AdmmSolver().Solve(full, settings);
  const QpSolution b = AdmmSolver().Solve(upper, settings);
  ASSERT_EQ(a.status, Status::kSuccess);
  ASSERT_EQ(b.status, Status::kSuccess);
  EXPECT_LE((a.x - b.x).cwiseAbs().maxCoeff(), 1e-12);
}

// Residuals of a hand-made point: x = (1, 0.5), y = (0.3, −0.2).
TEST(QpValidationTest, ResidualsMatchHandComputation) {
  const QpProblem p = Good();
  const Eigen::Vector2d x(1.0, 0.5);
  const Eigen::Vector2d y(0.3, -0.2);
  const QpResiduals r = ComputeResiduals(p, x, y);
  // Ax = (1.5, 0.5): row 0 exceeds u = 1 by 0.5, row 1 exceeds 0.25 by 0.25.
  EXPECT_DOUBLE_EQ(r.primal, 0.5);
  // Px + q + Aᵀy = (1 − 1 + 0.3, 0.5 + 0.3 − 0.2) = (0.3, 0.6).
  EXPECT_DOUBLE_EQ(r.dual, 0.6);
  // ½xᵀPx + qᵀx = 0.625 − 1.
  EXPECT_DOUBLE_EQ(r.objective, -0.375);
  // |xᵀPx + qᵀx + uᵀy⁺ + lᵀy⁻| = |1.25 − 1 + 0.3 − 0.05| = 0.5.
  EXPECT_DOUBLE_EQ(r.gap, 0.5);
  // A positive multiplier on a row without upper bound makes the gap infinite.
  QpProblem open = p;
  open.u[0] = INFINITY;
  EXPECT_TRUE(std::isinf(ComputeResiduals(open, x, y).gap));
  // No duals: r_d is infinite, but the primal-only check still works.
  EXPECT_TRUE(std::isinf(ComputeResiduals(p, x, Eigen::VectorXd()).dual));
  QpSettings loose;
  loose.eps_abs = 0.6;
  loose.eps_rel = 0.0;
  EXPECT_TRUE(ResidualsWithinTolerance(p, x, Eigen::VectorXd(), loose, /*check_dual=*/false));
  EXPECT_FALSE(ResidualsWithinTolerance(p, x, Eigen::VectorXd(), loose, /*check_dual=*/true));
  loose.eps_abs = 0.4;
  EXPECT_FALSE(ResidualsWithinTolerance(p, x, y, loose, /*check_dual=*/false));
}

// A backend that returns a fixed (x, y) and calls it a success: Solve()'s own judgement is
// all that stands between it and the caller.
class FixedAnswerSolver final : public QpSolver {
 public:
  FixedAnswerSolver(Eigen::VectorXd x, Eigen::VectorXd y) : x_(std::move(x)), y_(std::move(y)) {}
  std::string name() const override { return "fixed_answer"; }
  QpCapabilities capabilities() const override { return QpCapabilities{}; }

 protected:
  QpSolution DoSolve(const QpProblem&, const QpSettings&) const override {
    QpSolution s;
    s.status = Status::kSuccess;
    s.x = x_;
    s.y = y_;
    return s;
  }

 private:
  Eigen::VectorXd x_, y_;
};

// Good() has the optimum x* = (0.75, 0.25), y* = (0.25, −0.5) (row 0 at u = 1, f* = −0.4375).
// x = (0.25, 0.25), y = (0.75, −1) is feasible and stationary (r_p = r_d = 0) but not
// complementary: row 0 is slack with y₀ > 0, so gap = xᵀPx + qᵀx + uᵀy⁺ + lᵀy⁻
// = 0.125 − 0.25 + 0.75 − 0.25 = 0.375 and f = −0.1875, far above f*.
TEST(QpValidationTest, SuccessWithALargeDualityGapIsDowngraded) {
  const QpProblem p = Good();
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-6;
  const Eigen::Vector2d x(0.25, 0.25), y(0.75, -1.0);
  const QpSolution bad = FixedAnswerSolver(x, y).Solve(p, settings);
  EXPECT_DOUBLE_EQ(bad.residuals.primal, 0.0);
  EXPECT_DOUBLE_EQ(bad.residuals.dual, 0.0);
  EXPECT_DOUBLE_EQ(bad.residuals.gap, 0.375);
  EXPECT_DOUBLE_EQ(bad.objective, -0.1875);
  EXPECT_EQ(bad.status, Status::kApproximate);
  // Tolerance eps_abs + eps_rel·max(|xᵀPx|, |qᵀx|, |uᵀy⁺ + lᵀy⁻|) = 1e-6 + 1e-6·0.5.
  EXPECT_NE(bad.message.find("fixed_answer reported success"), std::string::npos) << bad.message;
  EXPECT_NE(bad.message.find("duality gap 0.375 exceeds its tolerance 1.5e-06"),
            std::string::npos)
      << bad.message;
  EXPECT_FALSE(ResidualsWithinTolerance(p, x, y, settings));
  // Primal-only judgement (no duals) does not see the gap.
  EXPECT_TRUE(ResidualsWithinTolerance(p, x, y, settings, /*check_dual=*/false));

  const Eigen::Vector2d x_star(0.75, 0.25), y_star(0.25, -0.5);
  const QpSolution good = FixedAnswerSolver(x_star, y_star).Solve(p, settings);
  EXPECT_EQ(good.status, Status::kSuccess) << good.message;
  EXPECT_EQ(good.message, "");
  EXPECT_NEAR(good.residuals.gap, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(good.objective, -0.4375);

  // The gap's scale is max(|xᵀPx|, |qᵀx|, |uᵀy⁺ + lᵀy⁻|) = max(0.125, 0.25, 0.5): a relative
  // tolerance just above 0.375 / 0.5 accepts the point, one just below does not.
  QpSettings relative;
  relative.eps_abs = 0.0;
  relative.eps_rel = 0.76;
  EXPECT_EQ(FixedAnswerSolver(x, y).Solve(p, relative).status, Status::kSuccess);
  relative.eps_rel = 0.74;
  EXPECT_EQ(FixedAnswerSolver(x, y).Solve(p, relative).status, Status::kApproximate);
}

}  // namespace
}  // namespace trajlab
