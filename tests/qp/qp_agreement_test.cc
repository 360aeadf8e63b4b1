// All backends agree on 200 random strictly convex QPs with mixed equality / inequality / box
// rows (issue 4): admm, ipopt, ipm, nlopt, ceres on every problem, kkt on the equality-only ones
// (one in five), each against the brute-force active-set optimum (tests/qp/qp_test_support.h)
// with the accuracy it documents (docs/qp_backends.md, "Agreement"). kkt must refuse the
// problems with inequality rows (unsupported), never answer them.
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ceres_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/ipopt_solver.h"
#include "solvers/qp/kkt_solver.h"
#include "solvers/qp/nlopt_solver.h"
#include "tests/qp/qp_test_support.h"

namespace trajlab {
namespace {

struct Contender {
  std::string name;
  std::function<std::unique_ptr<QpSolver>()> make;
  double eps;          // eps_abs = eps_rel of its solves
  double x_tolerance;  // ‖x − x*‖∞ ≤ x_tolerance·(1 + ‖x*‖∞)
  double objective_tolerance;  // |f − f*| ≤ objective_tolerance·(1 + |f*|)
  double worst_x = 0.0;        // measured, printed at the end
  double worst_objective = 0.0;
  int compared = 0;
};

TEST(QpBackendsAgreement, TwoHundredRandomStrictlyConvexQps) {
  AdmmOptions polished;
  polished.polish = true;
  std::vector<Contender> contenders = {
      {"admm", [polished] { return std::make_unique<AdmmSolver>(polished); }, 1e-8, 1e-6, 1e-6},
      {"ipopt", [] { return MakeIpoptSolver(); }, 1e-7, 1e-6, 1e-6},
      {"ipm", [] { return std::make_unique<IpmSolver>(); }, 1e-7, 1e-6, 1e-6},
      {"nlopt", [] { return MakeNloptSolver(); }, 1e-7, 1e-6, 1e-6},
      {"ceres", [] { return MakeCeresSolver(); }, 1e-7, 1e-6, 1e-6},
      {"kkt", [] { return std::make_unique<KktSolver>(); }, 1e-9, 1e-9, 1e-10},
  };
  std::mt19937 rng(4242);
  constexpr int kProblems = 200;
  int equality_only_problems = 0;
  int active_inequalities = 0;
  for (int t = 0; t < kProblems; ++t) {
    const bool equality_only = t % 5 == 0;
    equality_only_problems += equality_only;
    const testing_util::RandomQp qp = testing_util::MakeRandomQp(&rng, 5, equality_only);
    const testing_util::BruteForceOptimum truth =
        testing_util::BruteForce(qp.P, qp.q, qp.A, qp.l, qp.u);
    ASSERT_TRUE(truth.found) << "problem " << t;
    const Eigen::VectorXd ax = qp.A * truth.x;
    for (Eigen::Index i = 0; i < ax.size(); ++i) {
      if (qp.l[i] != qp.u[i] &&
          (std::abs(ax[i] - qp.l[i]) < 1e-9 || std::abs(ax[i] - qp.u[i]) < 1e-9)) {
        ++active_inequalities;
      }
    }
    const QpProblem problem = qp.ToProblem();
    const double x_scale = 1.0 + truth.x.lpNorm<Eigen::Infinity>();
    const double f_scale = 1.0 + std::abs(truth.objective);
    for (Contender& c : contenders) {
      QpSettings settings;
      settings.eps_abs = settings.eps_rel = c.eps;
      settings.max_iter = 100000;
      const QpSolution s = c.make()->Solve(problem, settings);
      if (c.name == "kkt" && !equality_only) {
        EXPECT_EQ(s.status, Status::kUnsupported) << "problem " << t << ": " << s.message;
        continue;
      }
      ASSERT_EQ(s.status, Status::kSuccess) << c.name << " problem " << t << ": " << s.message;
      const double x_error = (s.x - truth.x).lpNorm<Eigen::Infinity>() / x_scale;
      const double f_error = std::abs(s.objective - truth.objective) / f_scale;
      EXPECT_LE(x_error, c.x_tolerance) << c.name << " problem " << t;
      EXPECT_LE(f_error, c.objective_tolerance) << c.name << " problem " << t;
      c.worst_x = std::max(c.worst_x, x_error);
      c.worst_objective = std::max(c.worst_objective, f_error);
      ++c.compared;
    }
  }
  EXPECT_EQ(equality_only_problems, kProblems / 5);
  // The set must exercise inequality rows that are active at the optimum.
  EXPECT_GE(active_inequalities, kProblems / 2);
  for (const Contender& c : contenders) {
    EXPECT_EQ(c.compared, c.name == "kkt" ? equality_only_problems : kProblems) << c.name;
    std::ostringstream os;
    os << c.name << ": " << c.compared << " problems, max ‖x − x*‖∞/(1+‖x*‖∞) = " << c.worst_x
       << ", max |f − f*|/(1+|f*|) = " << c.worst_objective;
    std::cout << "[agreement] " << os.str() << "\n";
    RecordProperty(c.name, os.str());
  }
}

}  // namespace
}  // namespace trajlab
