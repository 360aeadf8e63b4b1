// The ipm backend against independent truth beyond the shared backend suites (closed forms,
// 200 random QPs vs brute force, Maros–Mészáros: qp_backends_test): the kkt backend on
// equality-only trajectory QPs, weak duality on the project's corridor and min-snap QPs (a
// primal-feasible x and sign-correct y with zero gap is optimal whatever solver found it),
// an infeasible corridor QP, rows without coefficients and the options contract.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/problems/qp_problem_set.h"
#include "solvers/formulation/bezier_corridor.h"
#include "solvers/formulation/min_snap.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/kkt_solver.h"
#include "tests/qp/qp_test_support.h"

namespace trajlab {
namespace {

QpSettings Tolerance(double eps) {
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = eps;
  return settings;
}

// Real trajectory QPs, equality-only (min_snap through a polyline, degree 7): the kkt
// backend's refined direct solve is the reference.
TEST(IpmTest, EqualityOnlyMinSnapQpsMatchTheKktBackend) {
  for (int segments : {3, 8, 20}) {
    MinSnapInput input;
    input.waypoints.resize(2, segments + 1);
    input.durations.resize(segments);
    for (int j = 0; j <= segments; ++j) {
      input.waypoints.col(j) = Eigen::Vector2d(j * 1.0, (j % 3) * 0.7 - 0.5 * (j % 2));
      if (j < segments) input.durations[j] = 1.0 + 0.5 * (j % 4);
    }
    QpProblem problem;
    std::string message;
    ASSERT_EQ(BuildMinSnapQp(input, &problem, &message), Status::kSuccess) << message;
    const QpSolution kkt = KktSolver().Solve(problem, Tolerance(1e-10));
    ASSERT_EQ(kkt.status, Status::kSuccess) << kkt.message;
    const QpSolution ipm = IpmSolver().Solve(problem, Tolerance(1e-9));
    ASSERT_EQ(ipm.status, Status::kSuccess) << segments << " segments: " << ipm.message;
    const double scale = 1.0 + kkt.x.cwiseAbs().maxCoeff();
    EXPECT_LE((ipm.x - kkt.x).cwiseAbs().maxCoeff(), 1e-6 * scale) << segments << " segments";
    EXPECT_NEAR(ipm.objective, kkt.objective, 1e-8 * (1.0 + std::abs(kkt.objective)))
        << segments << " segments";
  }
}

// Weak duality: a primal-feasible x and a y with the right signs that satisfy stationarity
// (r_p, r_d ≈ 0) bound the optimum from both sides up to the duality gap
// |xᵀPx + qᵀx + uᵀy⁺ + lᵀy⁻|, so with trajlab's own r_p, r_d and gap near 0 the point is
// optimal, whichever solver produced it. Checked on every trajectory QP of the qp-bench set
// (min_snap, min_snap_ineq, and Bezier corridor QPs of three generated homes).
TEST(IpmTest, TrajectoryQpsEndAtACertifiedOptimum) {
  std::vector<QpBenchProblem> problems;
  std::string error;
  ASSERT_TRUE(BuildQpBenchProblems("", &problems, &error)) << error;
  int trajectory_problems = 0;
  for (const QpBenchProblem& p : problems) {
    if (p.family == "maros_meszaros") continue;
    ++trajectory_problems;
    const QpSolution s = IpmSolver().Solve(p.problem, Tolerance(1e-7));
    ASSERT_EQ(s.status, Status::kSuccess) << p.name << ": " << s.message;
    const double magnitude = std::max(1.0, std::abs(s.objective));
    EXPECT_LE(s.residuals.primal, 1e-6) << p.name;
    EXPECT_LE(s.residuals.dual, 1e-5 * magnitude) << p.name;
    EXPECT_LE(s.residuals.gap, 1e-6 * magnitude) << p.name;
    // Sign-correct multipliers: y ≥ 0 only where the upper bound is finite, y ≤ 0 only where
    // the lower bound is.
    for (Eigen::Index i = 0; i < s.y.size(); ++i) {
      if (s.y[i] > 1e-9) {
        EXPECT_TRUE(std::isfinite(p.problem.u[i])) << p.name << " row " << i;
      }
      if (s.y[i] < -1e-9) {
        EXPECT_TRUE(std::isfinite(p.problem.l[i])) << p.name << " row " << i;
      }
    }
  }
  EXPECT_EQ(trajectory_problems, 9);
}

// LPs (P = 0) with a closed-form optimum: min cᵀx over a box, plus general rows that are slack
// at the optimum, x*_j = lo_j where c_j > 0 and hi_j where c_j < 0. Near μ = 0 the Newton
// systems of such degenerate problems lose accuracy; the end game must still return an optimum
// (it keeps the last acceptable iterate) rather than stall.
TEST(IpmTest, LinearProgramsWithClosedFormOptimum) {
  std::mt19937 rng(26);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.1, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 2 + trial % 39;
    const int m = 1 + trial % 17;
    Eigen::VectorXd c(n), lo(n), hi(n), x_star(n);
    for (int j = 0; j < n; ++j) {
      c[j] = normal(rng);
      if (std::abs(c[j]) < 0.05) c[j] = 0.5;
      lo[j] = normal(rng) - uniform(rng);
      hi[j] = lo[j] + 2.0 * uniform(rng);
      x_star[j] = c[j] > 0.0 ? lo[j] : hi[j];
    }
    Eigen::MatrixXd A(m + n, n);
    Eigen::VectorXd l(m + n), u(m + n);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) A(i, j) = normal(rng);
      const double at_star = A.row(i).dot(x_star);
      l[i] = -INFINITY;
      u[i] = at_star + uniform(rng);  // slack at the optimum
    }
    A.bottomRows(n) = Eigen::MatrixXd::Identity(n, n);
    l.tail(n) = lo;
    u.tail(n) = hi;
    const QpProblem lp = testing_util::DenseQp(Eigen::MatrixXd::Zero(n, n), c, A, l, u);
    const QpSolution s = IpmSolver().Solve(lp, Tolerance(1e-7));
    ASSERT_EQ(s.status, Status::kSuccess) << "trial " << trial << ": " << s.message;
    EXPECT_LE((s.x - x_star).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + x_star.cwiseAbs().maxCoeff()))
        << "trial " << trial;
    EXPECT_NEAR(s.objective, c.dot(x_star), 1e-6 * (1.0 + std::abs(c.dot(x_star))))
        << "trial " << trial;
  }
}

// Random sparse LPs with rows of every kind (equality, one-sided, two-sided, free) around a
// feasible point x0 (so always feasible) and every variable boxed around x0: optimal by weak duality (trajlab's r_p, r_d and gap
// near 0). On such problems an earlier version stalled ("no progress") after the Newton
// systems lost their accuracy near μ = 0.
TEST(IpmTest, DegenerateLinearProgramsEndAtACertifiedOptimum) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 80; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 40);
    const int m = 1 + static_cast<int>(rng() % 60);
    Eigen::MatrixXd A(m, n);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) A(i, j) = uniform(rng) < 0.3 ? normal(rng) : 0.0;
    }
    const Eigen::VectorXd x0 = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    const Eigen::VectorXd ax = A * x0;
    Eigen::VectorXd l(m + n), u(m + n);
    for (int i = 0; i < m; ++i) {
      const double r = uniform(rng);
      if (r < 0.15) {
        l[i] = u[i] = ax[i];
      } else if (r < 0.4) {
        l[i] = ax[i] - uniform(rng), u[i] = INFINITY;
      } else if (r < 0.65) {
        l[i] = -INFINITY, u[i] = ax[i] + uniform(rng);
      } else if (r < 0.95) {
        l[i] = ax[i] - uniform(rng), u[i] = ax[i] + uniform(rng);
      } else {
        l[i] = -INFINITY, u[i] = INFINITY;
      }
    }
    Eigen::MatrixXd rows(m + n, n);
    rows << A, Eigen::MatrixXd::Identity(n, n);
    l.tail(n) = x0.array() - 5.0;
    u.tail(n) = x0.array() + 5.0;
    const Eigen::VectorXd c = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    const QpProblem lp = testing_util::DenseQp(Eigen::MatrixXd::Zero(n, n), c, rows, l, u);
    const QpSolution s = IpmSolver().Solve(lp, Tolerance(1e-7));
    ASSERT_EQ(s.status, Status::kSuccess) << "trial " << trial << ": " << s.message;
    const double magnitude = 1.0 + std::abs(s.objective);
    EXPECT_LE(s.residuals.primal, 1e-6) << "trial " << trial;
    EXPECT_LE(s.residuals.dual, 1e-6 * magnitude) << "trial " << trial;
    EXPECT_LE(s.residuals.gap, 1e-6 * magnitude) << "trial " << trial;
  }
}

// The L-shaped corridor of the formulation tests with times no robot can meet (3 m and
// 3.6 m in 2 s each at v_max = 0.5 m/s): a Farkas certificate, not a stall.
TEST(IpmTest, InfeasibleCorridorQpGetsACertificate) {
  BezierCorridorInput input;
  input.boxes = {AxisAlignedBox{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(3.2, 0.4)},
                 AxisAlignedBox{Eigen::Vector2d(2.8, 0.0), Eigen::Vector2d(3.2, 4.0)}};
  input.durations = Eigen::Vector2d(2.0, 2.0);
  input.start = Eigen::Vector2d(0.2, 0.2);
  input.goal = Eigen::Vector2d(3.0, 3.8);
  input.limits.v_max = 0.5;
  input.limits.a_max = 0.5;
  BezierCorridorFormulation formulation;
  QpProblem problem;
  std::string message;
  ASSERT_EQ(formulation.Build(input, &problem, &message), Status::kSuccess) << message;
  const QpSolution s = IpmSolver().Solve(problem, Tolerance(1e-6));
  EXPECT_EQ(s.status, Status::kInfeasible) << s.message;
  EXPECT_NE(s.message.find("certificate"), std::string::npos) << s.message;
  // The certificate direction names limit rows (what the retry reacts to).
  const std::vector<TightConstraint> tight = formulation.TightestConstraints(problem, s, 3);
  ASSERT_FALSE(tight.empty());
  EXPECT_TRUE(tight[0].label.kind == RowLabel::Kind::kVelocity ||
              tight[0].label.kind == RowLabel::Kind::kAcceleration)
      << tight[0].description;
}

// Whenever ipm says infeasible, the y it returns is a Farkas certificate of the problem
// (checked here on the unscaled data, independently of ipm's own scaled test; before the fix
// the multipliers were returned even when only the last step had certified, and 137 of 265
// such answers in a 300-problem fuzz run carried no certificate).
TEST(IpmTest, InfeasibleAnswersCarryAFarkasCertificate) {
  const testing_util::InfeasibleSweep sweep =
      testing_util::SweepInfeasibleQps(IpmSolver(), Tolerance(1e-6), 2026, 150, 1e-5);
  EXPECT_EQ(sweep.successes, 0);
  EXPECT_GE(sweep.infeasible, 120);  // the others: unbounded (also a valid certificate) or a stall
  for (const std::string& failure : sweep.bad_certificates) ADD_FAILURE() << failure;
}

// A small positive curvature is not a recession direction: min ½·1e-8·x² − x (s.t. x ≥ 0)
// has its minimum −5e7 at x = 1e8, which both certificates' absolute tests used to call
// unbounded. A genuinely flat direction (the same with P = 0) is still unbounded.
TEST(IpmTest, SmallCurvatureIsBoundedAndZeroCurvatureIsUnbounded) {
  for (const double curvature : {1e-8, 1e-6}) {
    const QpProblem problem = testing_util::DenseQp(
        Eigen::MatrixXd::Constant(1, 1, curvature), Eigen::VectorXd::Constant(1, -1.0),
        Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Zero(1),
        Eigen::VectorXd::Constant(1, INFINITY));
    const QpSolution s = IpmSolver().Solve(problem, Tolerance(1e-9));
    ASSERT_EQ(s.status, Status::kSuccess) << curvature << ": " << s.message;
    EXPECT_NEAR(s.objective, -0.5 / curvature, 1e-6 * 0.5 / curvature);
  }
  const QpProblem flat = testing_util::DenseQp(
      Eigen::MatrixXd::Zero(1, 1), Eigen::VectorXd::Constant(1, -1.0), Eigen::MatrixXd::Ones(1, 1),
      Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, INFINITY));
  EXPECT_EQ(IpmSolver().Solve(flat, Tolerance(1e-6)).status, Status::kUnbounded);
}

// A row without coefficients is 0 ≤ … ≤ 0-style: harmless when 0 ∈ [l, u], a proof of
// infeasibility otherwise. A free row (both bounds infinite) is ignored.
TEST(IpmTest, RowsWithoutCoefficientsAndFreeRows) {
  Eigen::MatrixXd A(3, 2);
  A << 1, 0,
       0, 0,
       1, 1;
  const Eigen::VectorXd q = Eigen::Vector2d(-2.0, -2.0);
  const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(2, 2);
  // min ½‖x‖² − 2(x1 + x2) s.t. x1 ≤ 1, −1 ≤ 0 ≤ 1, x1 + x2 free: x* = (1, 2).
  QpProblem ok = testing_util::DenseQp(P, q, A, Eigen::Vector3d(-INFINITY, -1.0, -INFINITY),
                                       Eigen::Vector3d(1.0, 1.0, INFINITY));
  const QpSolution solved = IpmSolver().Solve(ok, Tolerance(1e-9));
  ASSERT_EQ(solved.status, Status::kSuccess) << solved.message;
  EXPECT_NEAR(solved.x[0], 1.0, 1e-7);
  EXPECT_NEAR(solved.x[1], 2.0, 1e-7);
  EXPECT_NEAR(solved.y[0], 1.0, 1e-6);  // Px + q + Aᵀy = 0 on the active row
  EXPECT_EQ(solved.y[1], 0.0);
  EXPECT_EQ(solved.y[2], 0.0);

  QpProblem impossible = ok;
  impossible.l[1] = 0.5;  // 0·x ≥ 0.5
  const QpSolution refused = IpmSolver().Solve(impossible, Tolerance(1e-9));
  EXPECT_EQ(refused.status, Status::kInfeasible) << refused.message;
  EXPECT_NE(refused.message.find("row 1"), std::string::npos) << refused.message;
}

TEST(IpmTest, InvalidOptionsSayWhich) {
  struct Case {
    const char* field;
    void (*set)(IpmOptions*);
  };
  const Case cases[] = {
      {"step_fraction", [](IpmOptions* o) { o->step_fraction = 1.0; }},
      {"primal_regularization", [](IpmOptions* o) { o->primal_regularization = 0.0; }},
      {"dual_regularization", [](IpmOptions* o) { o->dual_regularization = -1.0; }},
      {"refinement_steps", [](IpmOptions* o) { o->refinement_steps = -1; }},
      {"gap_factor", [](IpmOptions* o) { o->gap_factor = NAN; }},
      {"eps_prim_inf", [](IpmOptions* o) { o->eps_prim_inf = 0.0; }},
      {"infeasibility_growth", [](IpmOptions* o) { o->infeasibility_growth = 1.0; }},
      {"stall_iterations", [](IpmOptions* o) { o->stall_iterations = 0; }},
      {"infinity", [](IpmOptions* o) { o->infinity = 0.0; }},
  };
  const QpProblem problem =
      testing_util::DenseQp(Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Ones(1),
                            Eigen::MatrixXd::Ones(1, 1), -Eigen::VectorXd::Ones(1),
                            Eigen::VectorXd::Ones(1));
  std::string why;
  EXPECT_TRUE(IpmOptions{}.IsValid(&why)) << why;
  for (const Case& c : cases) {
    IpmOptions options;
    c.set(&options);
    EXPECT_FALSE(options.IsValid(&why)) << c.field;
    EXPECT_NE(why.find(c.field), std::string::npos) << c.field << ": " << why;
    const QpSolution s = IpmSolver(options).Solve(problem, Tolerance(1e-6));
    EXPECT_EQ(s.status, Status::kInvalidInput) << c.field;
    EXPECT_NE(s.message.find("ipm options"), std::string::npos) << s.message;
  }
}

}  // namespace
}  // namespace trajlab
