// The ipopt, ipm, nlopt and ceres backends on small QPs whose optimum is known independently:
// closed forms and a hand-derived active set (random QPs: qp_agreement_test.cc).
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "solvers/qp/ceres_solver.h"
#include "solvers/qp/ipopt_solver.h"
#include "solvers/qp/nlopt_solver.h"
#include "tests/qp/qp_backends_test_util.h"

namespace trajlab {
namespace {

using testing_util::BackendUnderTest;
using testing_util::Backends;
using testing_util::DenseQp;
using testing_util::TightSettings;
using testing_util::MakeRandomQp;
using testing_util::RandomQp;

constexpr double kInf = INFINITY;

Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double value : values) v[i++] = value;
  return v;
}

// Asserts the solve succeeded and trajlab's own residuals are small.
void ExpectSolved(const QpSolution& s, const std::string& backend) {
  ASSERT_EQ(s.status, Status::kSuccess) << backend << ": " << s.message;
  EXPECT_LE(s.residuals.primal, 1e-6) << backend;
  EXPECT_LE(s.residuals.dual, 1e-6) << backend;
}

// ---------------------------------------------------------------- closed forms

// min ½‖x‖² s.t. Ax = b: x* = Aᵀ(AAᵀ)⁻¹b and, from x + Aᵀy = 0, y* = −(AAᵀ)⁻¹b.
TEST(QpBackends, EqualityConstrainedLeastNorm) {
  Eigen::MatrixXd A(2, 4);
  A << 1, 2, 0, -1,
       0, 1, 3, 1;
  const Eigen::VectorXd b = Vec({1.0, -2.0});
  const Eigen::VectorXd y_star = -(A * A.transpose()).ldlt().solve(b);
  const Eigen::VectorXd x_star = -A.transpose() * y_star;
  const QpProblem problem =
      DenseQp(Eigen::MatrixXd::Identity(4, 4), Eigen::VectorXd::Zero(4), A, b, b);
  for (const BackendUnderTest& backend : Backends()) {
    const QpSolution s = backend.make()->Solve(problem, TightSettings());
    ExpectSolved(s, backend.name);
    EXPECT_LE((s.x - x_star).lpNorm<Eigen::Infinity>(), backend.x_tolerance) << backend.name;
    EXPECT_LE((s.y - y_star).lpNorm<Eigen::Infinity>(), 1e-5) << backend.name;
  }
}

// min Σ ½p_i x_i² + q_i x_i over a box given as identity rows: x* = clamp(−q/p, lo, hi), and the
// row multiplier is y_i = −(p_i x_i + q_i): positive at an active upper bound, negative at an
// active lower bound, zero inside.
TEST(QpBackends, BoxConstrainedSeparable) {
  const Eigen::VectorXd p = Vec({1.0, 2.0, 4.0, 0.5});
  const Eigen::VectorXd q = Vec({-3.0, 4.0, 0.4, -0.25});
  const Eigen::VectorXd lo = Vec({-1.0, -1.0, -1.0, -kInf});
  const Eigen::VectorXd hi = Vec({1.0, 1.0, 1.0, 0.2});
  // Unconstrained minimisers: 3, −2, −0.1, 0.5 → x* = 1 (upper), −1 (lower), −0.1, 0.2 (upper).
  const Eigen::VectorXd x_star = Vec({1.0, -1.0, -0.1, 0.2});
  const Eigen::VectorXd y_star = Vec({2.0, -2.0, 0.0, 0.15});
  const QpProblem problem =
      DenseQp(p.asDiagonal(), q, Eigen::MatrixXd::Identity(4, 4), lo, hi);
  for (const BackendUnderTest& backend : Backends()) {
    const QpSolution s = backend.make()->Solve(problem, TightSettings());
    ExpectSolved(s, backend.name);
    EXPECT_LE((s.x - x_star).lpNorm<Eigen::Infinity>(), backend.x_tolerance) << backend.name;
    EXPECT_LE((s.y - y_star).lpNorm<Eigen::Infinity>(), 1e-5) << backend.name;
    EXPECT_GT(s.y[0], 0.0) << backend.name;  // active upper bound
    EXPECT_LT(s.y[1], 0.0) << backend.name;  // active lower bound
  }
}

// min (x1 − 2)² + (x2 − 1)² (P = 2I, q = (−4, −2)) subject to
//   row 0: x1 + x2 ≤ 2            active
//   row 1: −2·x1 ≤ −3.2 (x1 ≥ 1.6) active; a single-variable row with a negative coefficient
//   row 2: −1 ≤ x1 − x2 ≤ 3       inactive two-sided row
//   row 3: x2 ≥ −5                inactive single-variable row
// By hand: the projection of (2, 1) on row 0 is (1.5, 0.5), which violates row 1, so both are
// active: x* = (1.6, 0.4). Stationarity Px + q = (−0.8, −1.2) = −(y0·(1, 1) + y1·(−2, 0))
// gives y0 = 1.2 ≥ 0 (upper side) and y1 = 0.2 ≥ 0 (upper side of −2·x1 ≤ −3.2).
TEST(QpBackends, TwoDimensionalHandDerivedActiveSet) {
  Eigen::MatrixXd A(4, 2);
  A << 1, 1,
       -2, 0,
       1, -1,
       0, 1;
  const QpProblem problem = DenseQp(2.0 * Eigen::MatrixXd::Identity(2, 2), Vec({-4.0, -2.0}), A,
                                    Vec({-kInf, -kInf, -1.0, -5.0}), Vec({2.0, -3.2, 3.0, kInf}));
  const Eigen::VectorXd x_star = Vec({1.6, 0.4});
  const Eigen::VectorXd y_star = Vec({1.2, 0.2, 0.0, 0.0});
  for (const BackendUnderTest& backend : Backends()) {
    const QpSolution s = backend.make()->Solve(problem, TightSettings());
    ExpectSolved(s, backend.name);
    EXPECT_LE((s.x - x_star).lpNorm<Eigen::Infinity>(), backend.x_tolerance) << backend.name;
    EXPECT_LE((s.y - y_star).lpNorm<Eigen::Infinity>(), 1e-5) << backend.name;
    EXPECT_NEAR(s.objective, 0.4 * 0.4 + 0.6 * 0.6 - 5.0, 1e-6) << backend.name;
  }
}

// ---------------------------------------------------------------- infeasible / unbounded

// x1 + x2 ≤ 1 and x1 + x2 ≥ 2 cannot both hold.
TEST(QpBackends, PrimalInfeasibleIsNotASuccess) {
  Eigen::MatrixXd A(2, 2);
  A << 1, 1,
       1, 1;
  const QpProblem problem = DenseQp(Eigen::MatrixXd::Identity(2, 2), Vec({1.0, -1.0}), A,
                                    Vec({-kInf, 2.0}), Vec({1.0, kInf}));
  for (const BackendUnderTest& backend : Backends()) {
    const QpSolution s = backend.make()->Solve(problem, TightSettings());
    EXPECT_NE(s.status, Status::kSuccess) << backend.name;
    EXPECT_NE(s.status, Status::kApproximate) << backend.name;  // no "finished" claim either
    // ipopt, ipm and ceres certify infeasibility; SLSQP stalls at an infeasible point.
    const Status expected = backend.name == "nlopt" ? Status::kSolverError : Status::kInfeasible;
    EXPECT_EQ(s.status, expected) << backend.name << ": " << s.message;
  }
}

// min ½x1² − x2 s.t. x1 ≤ 1: x2 → +∞ drives the objective to −∞.
TEST(QpBackends, UnboundedIsNotASuccess) {
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(2, 2);
  P(0, 0) = 1.0;
  Eigen::MatrixXd A(1, 2);
  A << 1, 0;
  const QpProblem problem = DenseQp(P, Vec({0.0, -1.0}), A, Vec({-kInf}), Vec({1.0}));
  for (const BackendUnderTest& backend : Backends()) {
    const QpSolution s = backend.make()->Solve(problem, TightSettings());
    EXPECT_NE(s.status, Status::kSuccess) << backend.name;
    EXPECT_NE(s.status, Status::kApproximate) << backend.name;
    // ipopt: diverging iterates; nlopt: objective below -1e20; ceres, ipm: δx certificate.
    EXPECT_EQ(s.status, Status::kUnbounded) << backend.name << ": " << s.message;
  }
}

// ---------------------------------------------------------------- capabilities and options

TEST(QpBackends, NloptRefusesProblemsBeyondItsSizeLimit) {
  NloptOptions options;
  options.max_variables = 200;
  const auto solver = MakeNloptSolver(options);
  EXPECT_EQ(solver->capabilities().max_variables, 200);
  EXPECT_FALSE(solver->capabilities().sparse);
  const int n = 201;
  const QpProblem problem = DenseQp(Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Ones(n),
                                    Eigen::MatrixXd::Zero(0, n), Eigen::VectorXd(0),
                                    Eigen::VectorXd(0));
  const QpSolution s = solver->Solve(problem, TightSettings());
  EXPECT_EQ(s.status, Status::kUnsupported);
  EXPECT_NE(s.message.find("limited to 200 variables"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("201"), std::string::npos) << s.message;
  // At the limit it solves: min ½‖x‖² + 1ᵀx → x = −1.
  const int n_ok = 200;
  const QpProblem fits = DenseQp(Eigen::MatrixXd::Identity(n_ok, n_ok),
                                 Eigen::VectorXd::Ones(n_ok), Eigen::MatrixXd::Zero(0, n_ok),
                                 Eigen::VectorXd(0), Eigen::VectorXd(0));
  const QpSolution ok = solver->Solve(fits, TightSettings());
  ASSERT_EQ(ok.status, Status::kSuccess) << ok.message;
  EXPECT_LE((ok.x + Eigen::VectorXd::Ones(n_ok)).lpNorm<Eigen::Infinity>(), 1e-6);
}

TEST(QpBackends, NloptRefusesMoreEqualitiesThanVariables) {
  Eigen::MatrixXd A(3, 2);
  A << 1, 0,
       0, 1,
       1, 1;
  const QpProblem problem = DenseQp(Eigen::MatrixXd::Identity(2, 2), Vec({0.0, 0.0}), A,
                                    Vec({1.0, 1.0, 2.0}), Vec({1.0, 1.0, 2.0}));
  const QpSolution s = MakeNloptSolver()->Solve(problem, TightSettings());
  EXPECT_EQ(s.status, Status::kUnsupported);
  EXPECT_NE(s.message.find("equality rows"), std::string::npos) << s.message;
  // Ipopt refuses it too (more equality rows than degrees of freedom) ...
  const QpSolution by_ipopt = MakeIpoptSolver()->Solve(problem, TightSettings());
  EXPECT_EQ(by_ipopt.status, Status::kUnsupported) << by_ipopt.message;
  EXPECT_NE(by_ipopt.message.find("Not_Enough_Degrees_Of_Freedom"), std::string::npos);
  // ... while the augmented Lagrangian of ceres handles the redundant, consistent row.
  const QpSolution by_ceres = MakeCeresSolver()->Solve(problem, TightSettings());
  ExpectSolved(by_ceres, "ceres");
  EXPECT_LE((by_ceres.x - Vec({1.0, 1.0})).lpNorm<Eigen::Infinity>(), 1e-6);
}

TEST(QpBackends, DeclaredCapabilities) {
  const auto ipopt = MakeIpoptSolver();
  EXPECT_EQ(ipopt->name(), "ipopt");
  EXPECT_FALSE(ipopt->capabilities().thread_safe);  // sequential MUMPS: global state
  EXPECT_TRUE(ipopt->capabilities().sparse);
  EXPECT_TRUE(ipopt->capabilities().duals);
  const auto nlopt = MakeNloptSolver();
  EXPECT_EQ(nlopt->name(), "nlopt");
  EXPECT_TRUE(nlopt->capabilities().thread_safe);
  const auto ceres = MakeCeresSolver();
  EXPECT_EQ(ceres->name(), "ceres");
  EXPECT_TRUE(ceres->capabilities().thread_safe);
  EXPECT_TRUE(ceres->capabilities().warm_start);
}

TEST(QpBackends, InvalidOptionsAreReportedNotThrown) {
  const QpProblem problem = DenseQp(Eigen::MatrixXd::Identity(1, 1), Vec({1.0}),
                                    Eigen::MatrixXd::Ones(1, 1), Vec({-1.0}), Vec({1.0}));
  IpoptOptions ipopt_options;
  ipopt_options.mu_strategy = "probing";
  std::string why;
  EXPECT_FALSE(ipopt_options.IsValid(&why));
  QpSolution s = MakeIpoptSolver(ipopt_options)->Solve(problem, TightSettings());
  EXPECT_EQ(s.status, Status::kInvalidInput);
  EXPECT_NE(s.message.find("mu_strategy"), std::string::npos) << s.message;

  NloptOptions nlopt_options;
  nlopt_options.ftol_rel = 0.0;
  nlopt_options.xtol_rel = 0.0;
  s = MakeNloptSolver(nlopt_options)->Solve(problem, TightSettings());
  EXPECT_EQ(s.status, Status::kInvalidInput);
  EXPECT_NE(s.message.find("ftol_rel"), std::string::npos) << s.message;

  CeresOptions ceres_options;
  ceres_options.penalty_growth = 1.0;
  s = MakeCeresSolver(ceres_options)->Solve(problem, TightSettings());
  EXPECT_EQ(s.status, Status::kInvalidInput);
  EXPECT_NE(s.message.find("penalty_growth"), std::string::npos) << s.message;

  EXPECT_TRUE(IpoptOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(NloptOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(CeresOptions{}.IsValid(&why)) << why;
}

// The hand-derived 2-D problem of TwoDimensionalHandDerivedActiveSet, rows 0 and 1 only.
QpProblem TwoActiveRowsProblem() {
  Eigen::MatrixXd A(2, 2);
  A << 1, 1,
       -2, 0;
  return DenseQp(2.0 * Eigen::MatrixXd::Identity(2, 2), Vec({-4.0, -2.0}), A,
                 Vec({-kInf, -kInf}), Vec({2.0, -3.2}));
}

TEST(QpBackends, IterationLimitIsReported) {
  // With one iteration allowed.
  const QpProblem problem = TwoActiveRowsProblem();
  QpSettings settings = TightSettings();
  settings.max_iter = 1;
  for (const BackendUnderTest& backend : Backends()) {
    const QpSolution s = backend.make()->Solve(problem, settings);
    EXPECT_EQ(s.status, Status::kIterationLimit) << backend.name << ": " << s.message;
  }
}

TEST(QpBackends, TimeLimitIsReported) {
  // A limit of 1 ns has passed before any backend's first check (a status mapping, not a
  // timing assertion).
  const QpProblem problem = TwoActiveRowsProblem();
  QpSettings settings = TightSettings();
  settings.time_limit = 1e-9;
  for (const BackendUnderTest& backend : Backends()) {
    const QpSolution s = backend.make()->Solve(problem, settings);
    EXPECT_EQ(s.status, Status::kTimeLimit) << backend.name << ": " << s.message;
  }
}

// The random-QP comparison against the brute-force optimum is qp_agreement_test.cc (all
// backends, 200 problems).

// nlopt and ceres declare thread safety: concurrent solves give the serial answers bit for bit.
// ipopt declares none, and serialises its calls, so concurrent calls are safe there too.
TEST(QpBackends, ConcurrentSolvesMatchSerialOnes) {
  std::mt19937 rng(7);
  std::vector<QpProblem> problems;
  for (int t = 0; t < 8; ++t) {
    const RandomQp qp = MakeRandomQp(&rng);
    problems.push_back(DenseQp(qp.P, qp.q, qp.A, qp.l, qp.u));
  }
  for (const BackendUnderTest& backend : Backends()) {
    const auto solver = backend.make();
    std::vector<Eigen::VectorXd> serial;
    for (const QpProblem& problem : problems) {
      serial.push_back(solver->Solve(problem, TightSettings()).x);
    }
    std::vector<Eigen::VectorXd> parallel(problems.size());
    auto work = [&](size_t first) {
      for (size_t i = first; i < problems.size(); i += 2) {
        parallel[i] = solver->Solve(problems[i], TightSettings()).x;
      }
    };
    std::thread a(work, 0);
    std::thread b(work, 1);
    a.join();
    b.join();
    for (size_t i = 0; i < problems.size(); ++i) {
      EXPECT_EQ(parallel[i], serial[i]) << backend.name << " problem " << i;
    }
  }
}

}  // namespace
}  // namespace trajlab
