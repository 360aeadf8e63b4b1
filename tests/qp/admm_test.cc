// The admm backend against independent truth: a brute-force enumeration of active sets with
// dense KKT solves (tiny random strictly convex QPs), the kkt backend (equality-only QPs),
// hand-made infeasible and unbounded problems, and its own warm start / limits contract.
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bench/problems/qp_problem_set.h"
#include "solvers/formulation/min_snap.h"
#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/kkt_solver.h"
#include "solvers/qp/qps_reader.h"
#include "tests/qp/qp_test_support.h"

namespace trajlab {
namespace {

using testing_util::Sparse;

// A feasible strictly convex QP: P = MᵀM + 0.1·I, rows of every kind around A·x_feasible
// (equality, lower only, upper only, box, free).
QpProblem RandomQp(std::mt19937* rng, int n, int m) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> width(0.1, 1.0);
  std::uniform_int_distribution<int> kind(0, 4);
  const auto random_matrix = [&](int rows, int cols) {
    Eigen::MatrixXd M(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) M(i, j) = normal(*rng);
    }
    return M;
  };
  QpProblem p;
  const Eigen::MatrixXd M = random_matrix(n, n);
  const Eigen::MatrixXd P = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.P = Sparse(P.triangularView<Eigen::Upper>());
  p.q = 3.0 * random_matrix(n, 1);
  p.c = normal(*rng);
  const Eigen::MatrixXd A = random_matrix(m, n);
  p.A = Sparse(A);
  const Eigen::VectorXd ax = A * random_matrix(n, 1);
  p.l.resize(m);
  p.u.resize(m);
  int equalities = 0;  // at most n − 1, so that the optimum is not overdetermined
  for (int i = 0; i < m; ++i) {
    int k = kind(*rng);
    if (k == 0 && equalities + 1 >= n) k = 3;
    equalities += k == 0;
    switch (k) {
      case 0: p.l[i] = p.u[i] = ax[i]; break;
      case 1: p.l[i] = ax[i] - width(*rng); p.u[i] = INFINITY; break;
      case 2: p.l[i] = -INFINITY; p.u[i] = ax[i] + width(*rng); break;
      case 3: p.l[i] = ax[i] - width(*rng); p.u[i] = ax[i] + width(*rng); break;
      default: p.l[i] = -INFINITY; p.u[i] = INFINITY; break;
    }
  }
  return p;
}

// The shared brute-force enumeration (tests/qp/qp_test_support.h) on the dense form of p.
bool BruteForceSolve(const QpProblem& p, Eigen::VectorXd* x_star) {
  const Eigen::MatrixXd P = Eigen::MatrixXd(p.P).selfadjointView<Eigen::Upper>();
  const testing_util::BruteForceOptimum optimum =
      testing_util::BruteForce(P, p.q, Eigen::MatrixXd(p.A), p.l, p.u);
  if (optimum.found) *x_star = optimum.x;
  return optimum.found;
}

// With polishing the active set is found exactly; without it, ADMM alone must still get
// within its (tight) tolerance of the true optimum.
TEST(AdmmTest, RandomStrictlyConvexQpsMatchBruteForce) {
  for (const bool polish : {true, false}) {
    std::mt19937 rng(20240611);
    std::uniform_int_distribution<int> size_n(1, 4);
    std::uniform_int_distribution<int> size_m(1, 6);
    QpSettings settings;
    settings.eps_abs = settings.eps_rel = polish ? 1e-8 : 1e-10;
    settings.max_iter = 200000;
    AdmmOptions options;
    options.polish = polish;
    const AdmmSolver solver(options);
    const double x_tolerance = polish ? 1e-6 : 1e-5;
    int compared = 0;
    for (int trial = 0; trial < 150; ++trial) {
      const QpProblem p = RandomQp(&rng, size_n(rng), size_m(rng));
      Eigen::VectorXd x_star;
      ASSERT_TRUE(BruteForceSolve(p, &x_star)) << "trial " << trial;
      const QpSolution s = solver.Solve(p, settings);
      ASSERT_EQ(s.status, Status::kSuccess) << "trial " << trial << ": " << s.message;
      const double scale = 1.0 + x_star.cwiseAbs().maxCoeff();
      EXPECT_LE((s.x - x_star).cwiseAbs().maxCoeff(), x_tolerance * scale)
          << "trial " << trial << (polish ? " polished" : "");
      const double f_star = p.Objective(x_star);
      EXPECT_NEAR(s.objective, f_star, 1e-7 * (1.0 + std::abs(f_star)) * scale * scale)
          << "trial " << trial << (polish ? " polished" : "");
      ++compared;
    }
    EXPECT_EQ(compared, 150);
  }
}

TEST(AdmmTest, EqualityOnlyQpsMatchKktBackend) {
  std::mt19937 rng(77);
  std::normal_distribution<double> normal;
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-9;
  settings.max_iter = 200000;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 6 + trial % 5;
    const int m = 2 + trial % 4;
    Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
    Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return normal(rng); });
    QpProblem p;
    p.P = Sparse((M.transpose() * M + Eigen::MatrixXd::Identity(n, n)).triangularView<Eigen::Upper>());
    p.q = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    p.A = Sparse(A);
    p.l = p.u = Eigen::VectorXd::NullaryExpr(m, [&] { return normal(rng); });
    const QpSolution admm = AdmmSolver().Solve(p, settings);
    const QpSolution kkt = KktSolver().Solve(p, settings);
    ASSERT_EQ(admm.status, Status::kSuccess) << admm.message;
    ASSERT_EQ(kkt.status, Status::kSuccess) << kkt.message;
    EXPECT_LE((admm.x - kkt.x).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial;
    EXPECT_LE((admm.y - kkt.y).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial;
  }
}

TEST(AdmmTest, BothVariableScalingModesSolveTheSameProblems) {
  std::mt19937 rng(5);
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-8;
  settings.max_iter = 200000;
  AdmmOptions full;
  full.variable_scaling = true;
  AdmmOptions none;
  none.scaling_iterations = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const QpProblem p = RandomQp(&rng, 3, 5);
    Eigen::VectorXd x_star;
    ASSERT_TRUE(BruteForceSolve(p, &x_star));
    for (const AdmmOptions& options : {full, none}) {
      const QpSolution s = AdmmSolver(options).Solve(p, settings);
      ASSERT_EQ(s.status, Status::kSuccess) << s.message;
      EXPECT_LE((s.x - x_star).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + x_star.norm()));
    }
  }
}

// A minimum-snap QP of the project's own formulation (singular P with dominant high-order
// columns) converges to the kkt backend's solution. With the cost scaling inside every Ruiz
// pass, ADMM stalled here at r_p ≈ 3e-3 (docs/qp.md, "Scaling").
TEST(AdmmTest, MinSnapQpMatchesKktBackend) {
  MinSnapInput input;
  input.waypoints.resize(2, 6);
  input.waypoints << 0, 1, 2, 2.5, 4, 5, 0, 0.5, -0.3, 1, 1.2, 0;
  input.durations = Eigen::VectorXd::LinSpaced(5, 0.8, 1.6);
  QpProblem p;
  std::string message;
  ASSERT_EQ(BuildMinSnapQp(input, &p, &message), Status::kSuccess) << message;
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-9;
  const QpSolution kkt = KktSolver().Solve(p, settings);
  ASSERT_EQ(kkt.status, Status::kSuccess) << kkt.message;
  // The default (rows-only equilibration) reaches 1e-7; the paper's full Ruiz scaling only
  // moderate accuracy on this problem (it stalls near r_d ≈ 1e-2 when asked for 1e-7).
  for (const bool variable_scaling : {false, true}) {
    AdmmOptions options;
    options.variable_scaling = variable_scaling;
    const double eps = variable_scaling ? 1e-5 : 1e-7;
    settings.eps_abs = settings.eps_rel = eps;
    settings.max_iter = 20000;
    const QpSolution admm = AdmmSolver(options).Solve(p, settings);
    ASSERT_EQ(admm.status, Status::kSuccess) << admm.message;
    EXPECT_NEAR(admm.objective, kkt.objective, 100 * eps * std::abs(kkt.objective))
        << "variable_scaling " << variable_scaling;
    EXPECT_LE((admm.x - kkt.x).cwiseAbs().maxCoeff(),
              1000 * eps * (1.0 + kkt.x.cwiseAbs().maxCoeff()))
        << "variable_scaling " << variable_scaling;
  }
}

// Termination on the duality gap (issue 15). On the qp-bench corridor QP of seed 2 the
// objective f* ≈ 1.8e-3 is small against ‖Px‖∞ and ‖q‖∞, so r_p and r_d met eps = 1e-4 while
// the objective was still 1.46e-4 (8 %) above ipm's optimum. With the gap in the test a success
// must lie within what the gap's tolerance grants, eps_abs + eps_rel·|f*| (≈ 1.0e-4 here,
// 5.6 % of f*), of the independent optimum (ipm at 1e-9); otherwise the answer must say
// `approximate`.
TEST(AdmmTest, LooseToleranceSuccessIsNearTheOptimum) {
  std::vector<QpBenchProblem> problems;
  std::string error;
  ASSERT_TRUE(BuildQpBenchProblems("", &problems, &error)) << error;
  const QpBenchProblem* corridor = nullptr;
  for (const QpBenchProblem& p : problems) {
    if (p.name == "bezier_corridor seed=2") corridor = &p;
  }
  ASSERT_NE(corridor, nullptr);
  QpSettings tight;
  tight.eps_abs = tight.eps_rel = 1e-9;
  const QpSolution truth = IpmSolver().Solve(corridor->problem, tight);
  ASSERT_EQ(truth.status, Status::kSuccess) << truth.message;
  QpSettings loose;
  loose.eps_abs = loose.eps_rel = 1e-4;
  const QpSolution admm = AdmmSolver().Solve(corridor->problem, loose);
  if (admm.status == Status::kApproximate) {
    EXPECT_NE(admm.message.find("gap"), std::string::npos) << admm.message;
    return;
  }
  ASSERT_EQ(admm.status, Status::kSuccess) << admm.message;
  const double granted = loose.eps_abs + loose.eps_rel * std::abs(truth.objective);
  EXPECT_LE(std::abs(admm.objective - truth.objective), granted)
      << "admm " << admm.objective << " vs ipm " << truth.objective << " after "
      << admm.iterations << " iterations";
}

// x1 + x2 ≥ 2 and x1 + x2 ≤ 1 cannot both hold.
TEST(AdmmTest, PrimalInfeasibleProblemIsReportedInfeasible) {
  QpProblem p;
  p.P = Sparse(Eigen::Matrix2d::Identity());
  p.q = Eigen::Vector2d(1.0, -1.0);
  Eigen::MatrixXd A(3, 2);
  A << 1, 1, 1, 1, 1, -1;
  p.A = Sparse(A);
  p.l = Eigen::Vector3d(2.0, -INFINITY, -5.0);
  p.u = Eigen::Vector3d(INFINITY, 1.0, 5.0);
  const QpSolution s = AdmmSolver().Solve(p, QpSettings{});
  EXPECT_EQ(s.status, Status::kInfeasible) << s.message;
  EXPECT_NE(s.message.find("primal infeasibility"), std::string::npos);
}

// min x1² − x2 subject to −1 ≤ x1 ≤ 1 and x2 ≥ 0: x2 → +∞ lowers the objective forever.
TEST(AdmmTest, DualInfeasibleProblemIsReportedUnbounded) {
  QpProblem p;
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  P(0, 0) = 2.0;
  p.P = Sparse(P);
  p.q = Eigen::Vector2d(0.0, -1.0);
  p.A = Sparse(Eigen::Matrix2d::Identity());
  p.l = Eigen::Vector2d(-1.0, 0.0);
  p.u = Eigen::Vector2d(1.0, INFINITY);
  const QpSolution s = AdmmSolver().Solve(p, QpSettings{});
  EXPECT_EQ(s.status, Status::kUnbounded) << s.message;
  EXPECT_NE(s.message.find("dual infeasibility"), std::string::npos);
}

// An unbounded LP (P = 0): min −x1 − x2 with x1 − x2 = 0, x ≥ 0.
TEST(AdmmTest, UnboundedLinearProgramIsReportedUnbounded) {
  QpProblem p;
  p.P = SparseMatrix(2, 2);
  p.q = Eigen::Vector2d(-1.0, -1.0);
  Eigen::MatrixXd A(3, 2);
  A << 1, -1, 1, 0, 0, 1;
  p.A = Sparse(A);
  p.l = Eigen::Vector3d(0.0, 0.0, 0.0);
  p.u = Eigen::Vector3d(0.0, INFINITY, INFINITY);
  EXPECT_EQ(AdmmSolver().Solve(p, QpSettings{}).status, Status::kUnbounded);
}

// admm's infeasible answers carry the certificate δy = yᵏ − yᵏ⁻¹ as y (the diverging iterate
// yᵏ itself only points that way asymptotically: ‖Aᵀy‖/‖y‖ was 2e-4 – 0.18 here), checked on
// the unscaled data.
TEST(AdmmTest, InfeasibleAnswersCarryAFarkasCertificate) {
  const testing_util::InfeasibleSweep sweep =
      testing_util::SweepInfeasibleQps(AdmmSolver(), QpSettings{}, 2027, 60, 1e-4);
  EXPECT_EQ(sweep.successes, 0);
  EXPECT_GE(sweep.infeasible, 45);  // the others: unbounded (also a valid certificate) or a stall
  for (const std::string& failure : sweep.bad_certificates) ADD_FAILURE() << failure;
}

// min ½·1e-8·x² − x, x ≥ 0 is bounded (minimum −5e7 at 1e8): the curvature is small but not
// zero relative to P itself, so no unboundedness certificate (it used to be one). admm may
// not reach 1e8 within its limit, but it must not call the problem unbounded.
TEST(AdmmTest, SmallCurvatureIsNotReportedUnbounded) {
  QpProblem p;
  p.P = Sparse(Eigen::MatrixXd::Constant(1, 1, 1e-8));
  p.q = Eigen::VectorXd::Constant(1, -1.0);
  p.A = Sparse(Eigen::MatrixXd::Ones(1, 1));
  p.l = Eigen::VectorXd::Zero(1);
  p.u = Eigen::VectorXd::Constant(1, INFINITY);
  const QpSolution s = AdmmSolver().Solve(p, QpSettings{});
  EXPECT_NE(s.status, Status::kUnbounded) << s.message;
  if (s.status == Status::kSuccess) {
    EXPECT_NEAR(s.objective, -5e7, 50.0);
  }
}

QpProblem Qafiro() {
  QpsModel model;
  std::string error;
  EXPECT_TRUE(ReadQpsFile(std::string(TRAJLAB_TEST_DATA_DIR) + "/maros_meszaros/QAFIRO.QPS", {},
                          &model, &error))
      << error;
  return model.problem;
}

TEST(AdmmTest, WarmStartFromTheSolutionConvergesInVeryFewIterations) {
  const QpProblem p = Qafiro();
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-6;
  settings.max_iter = 100000;
  AdmmOptions options;
  options.polish = true;  // an exact solution to start from
  const AdmmSolver solver(options);
  const QpSolution cold = solver.Solve(p, settings);
  ASSERT_EQ(cold.status, Status::kSuccess) << cold.message;
  settings.warm_start = true;
  settings.x0 = cold.x;
  settings.y0 = cold.y;
  const QpSolution warm = solver.Solve(p, settings);
  ASSERT_EQ(warm.status, Status::kSuccess) << warm.message;
  // The first termination check (every check_termination iterations) already passes.
  EXPECT_LE(warm.iterations, solver.options().check_termination);
  EXPECT_GT(cold.iterations, 10 * warm.iterations);
  EXPECT_NEAR(warm.objective, cold.objective, 1e-9 * std::abs(cold.objective));
}

TEST(AdmmTest, IterationLimitIsReported) {
  QpSettings settings;
  settings.max_iter = 7;
  const QpSolution s = AdmmSolver().Solve(Qafiro(), settings);
  EXPECT_EQ(s.status, Status::kIterationLimit) << s.message;
  EXPECT_EQ(s.iterations, 7);
  EXPECT_EQ(s.x.size(), 32);  // the last iterate is returned
}

TEST(AdmmTest, TimeLimitIsReported) {
  QpSettings settings;
  settings.time_limit = 1e-9;  // already over after the setup
  settings.max_iter = 100000;
  const QpSolution s = AdmmSolver().Solve(Qafiro(), settings);
  EXPECT_EQ(s.status, Status::kTimeLimit) << s.message;
  EXPECT_EQ(s.iterations, 1);
}

TEST(AdmmTest, PolishingMakesTheSolutionExact) {
  const QpProblem p = Qafiro();
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-4;
  AdmmOptions polish;
  polish.polish = true;
  const QpSolution unpolished = AdmmSolver().Solve(p, settings);  // polish is off by default
  const QpSolution polished = AdmmSolver(polish).Solve(p, settings);
  ASSERT_EQ(unpolished.status, Status::kSuccess);
  ASSERT_EQ(polished.status, Status::kSuccess);
  EXPECT_GT(unpolished.residuals.primal, 1e-8);
  EXPECT_LE(polished.residuals.primal, 1e-12);
  EXPECT_LE(polished.residuals.dual, 1e-12);
  EXPECT_NEAR(polished.objective, -1.59078179, 1e-8);  // opt_pdf_1997
}

double MaxEqualityViolation(const QpProblem& p, const Eigen::VectorXd& x) {
  const Eigen::VectorXd ax = p.A * x;
  double worst = 0.0;
  for (int i = 0; i < p.num_constraints(); ++i) {
    if (p.l[i] == p.u[i]) worst = std::max(worst, std::abs(ax[i] - p.l[i]));
  }
  return worst;
}

// A corridor-like QP (monomial min-snap through 10 waypoints, continuity equalities, box rows
// on sampled points) at the accuracy 1e-4: ADMM alone leaves the equality rows
// (waypoints, continuity) violated by ~1e-5, the polished answer must hold them to 1e-9
// (the corridor formulation needs continuity jumps ≤ 1e-6) and stay within tolerance.
TEST(AdmmTest, PolishedCorridorQpHoldsEqualityRowsExactly) {
  const QpProblem p = MinSnapWithInequalitiesQp(10);
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-4;
  settings.max_iter = 100000;
  const QpSolution unpolished = AdmmSolver().Solve(p, settings);
  ASSERT_EQ(unpolished.status, Status::kSuccess) << unpolished.message;
  EXPECT_FALSE(unpolished.polish_attempted);
  EXPECT_TRUE(unpolished.polish_report.empty());
  EXPECT_GT(MaxEqualityViolation(p, unpolished.x), 1e-8);  // so the check below can fail

  AdmmOptions options;
  options.polish = true;
  const QpSolution s = AdmmSolver(options).Solve(p, settings);
  ASSERT_EQ(s.status, Status::kSuccess) << s.message;
  EXPECT_TRUE(s.polish_attempted);
  EXPECT_FALSE(s.polish_report.empty());
  EXPECT_LE(MaxEqualityViolation(p, s.x), 1e-9) << s.polish_report;
  // Independent truth for the objective: a tight unpolished solve.
  settings.eps_abs = settings.eps_rel = 1e-9;
  const QpSolution tight = AdmmSolver().Solve(p, settings);
  ASSERT_EQ(tight.status, Status::kSuccess) << tight.message;
  EXPECT_NEAR(s.objective, tight.objective, 1e-3 * std::abs(tight.objective)) << s.polish_report;
}

// Stopped early (eps 0.3) ADMM often guesses the active set wrong. Whatever polishing does, it
// must say so: a rejected polish returns exactly the unpolished point (same iterations, same
// x bit for bit) with a "rejected: ..." report; an accepted one is no worse. Both must occur
// in this deterministic set, or the test would not exercise the fallback.
TEST(AdmmTest, RejectedPolishKeepsTheUnpolishedSolutionAndSaysSo) {
  std::mt19937 rng(99);
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 0.3;
  AdmmOptions polish;
  polish.polish = true;
  polish.polish_restore_equalities = false;  // the plain fallback: the unpolished point
  int accepted = 0;
  int rejected = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const QpProblem p = RandomQp(&rng, 4, 6);
    const QpSolution plain = AdmmSolver().Solve(p, settings);
    const QpSolution s = AdmmSolver(polish).Solve(p, settings);
    ASSERT_EQ(plain.status, s.status) << "trial " << trial;
    if (s.status != Status::kSuccess) continue;
    ASSERT_TRUE(s.polish_attempted) << "trial " << trial;
    if (s.polished) {
      ++accepted;
      EXPECT_EQ(s.polish_report.rfind("accepted", 0), 0u) << s.polish_report;
      EXPECT_LE(s.residuals.primal, std::max(plain.residuals.primal, 1e-10)) << "trial " << trial;
      EXPECT_LE(s.residuals.dual, std::max(plain.residuals.dual, 1e-10)) << "trial " << trial;
    } else {
      ++rejected;
      EXPECT_EQ(s.polish_report.rfind("rejected", 0), 0u) << s.polish_report;
      EXPECT_EQ(s.iterations, plain.iterations);
      EXPECT_TRUE(s.x == plain.x) << "trial " << trial;
      EXPECT_TRUE(s.y == plain.y) << "trial " << trial;
    }
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(rejected, 0);
}

TEST(AdmmTest, InvalidOptionsAreRejected) {
  const std::vector<std::pair<void (*)(AdmmOptions*), std::string>> cases = {
      {[](AdmmOptions* o) { o->rho = 0.0; }, "rho"},
      {[](AdmmOptions* o) { o->sigma = -1.0; }, "sigma"},
      {[](AdmmOptions* o) { o->alpha = 2.0; }, "alpha"},
      {[](AdmmOptions* o) { o->adaptive_rho_tolerance = 1.0; }, "adaptive_rho_tolerance"},
      {[](AdmmOptions* o) { o->check_termination = 0; }, "check_termination"},
      {[](AdmmOptions* o) { o->eps_prim_inf = 0.0; }, "eps_prim_inf"},
      {[](AdmmOptions* o) { o->scaling_iterations = -1; }, "scaling_iterations"},
  };
  for (const auto& [mutate, word] : cases) {
    AdmmOptions options;
    mutate(&options);
    std::string why;
    EXPECT_FALSE(options.IsValid(&why));
    EXPECT_NE(why.find(word), std::string::npos) << why;
    const QpSolution s = AdmmSolver(options).Solve(Qafiro(), QpSettings{});
    EXPECT_EQ(s.status, Status::kInvalidInput);
    EXPECT_NE(s.message.find("admm options"), std::string::npos) << s.message;
  }
  std::string why;
  EXPECT_TRUE(AdmmOptions{}.IsValid(&why)) << why;
}

// thread_safe = true: one solver object used from several threads gives the sequential
// answer bit for bit.
TEST(AdmmTest, ConcurrentSolvesGiveTheSequentialResult) {
  const QpProblem p = Qafiro();
  const AdmmSolver solver;
  const QpSolution reference = solver.Solve(p, QpSettings{});
  ASSERT_EQ(reference.status, Status::kSuccess);
  std::vector<QpSolution> results(4);
  std::vector<std::thread> threads;
  for (QpSolution& result : results) {
    threads.emplace_back([&solver, &p, &result] { result = solver.Solve(p, QpSettings{}); });
  }
  for (std::thread& t : threads) t.join();
  for (const QpSolution& result : results) {
    EXPECT_EQ(result.status, Status::kSuccess);
    EXPECT_EQ(result.iterations, reference.iterations);
    EXPECT_TRUE(result.x == reference.x);
    EXPECT_TRUE(result.y == reference.y);
  }
}

TEST(AdmmTest, DeclaresItsCapabilities) {
  const QpCapabilities caps = AdmmSolver().capabilities();
  EXPECT_TRUE(caps.equality_constraints && caps.inequality_constraints && caps.sparse &&
              caps.warm_start && caps.duals && caps.thread_safe);
  EXPECT_EQ(caps.max_variables, 0);
}

}  // namespace
}  // namespace trajlab
