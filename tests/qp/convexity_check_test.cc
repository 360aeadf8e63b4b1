// Issue 19, found 5: a QP whose P has a negative eigenvalue reaches no backend. Truth: the
// eigenvalues of the dense matrix (Eigen's self-adjoint eigensolver, a second method).
#include <cmath>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/split_mix64.h"
#include "solvers/qp/convexity_check.h"
#include "solvers/qp/qp_registry.h"
#include "tests/qp/qp_test_support.h"

namespace trajlab {
namespace {

using testing_util::Sparse;

// Q·diag(eigenvalues)·Qᵀ with a random orthogonal Q.
Eigen::MatrixXd WithEigenvalues(const Eigen::VectorXd& eigenvalues, SplitMix64* rng) {
  const int n = static_cast<int>(eigenvalues.size());
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) m(i, j) = rng->UniformUnit() - 0.5;
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(m);
  const Eigen::MatrixXd Q = qr.householderQ();
  Eigen::MatrixXd P = Q * eigenvalues.asDiagonal() * Q.transpose();
  return 0.5 * (P + P.transpose());
}

TEST(ConvexityCheck, AgreesWithTheEigenvaluesOfRandomMatrices) {
  SplitMix64 rng(5);
  int rejected = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = static_cast<int>(rng.UniformInt(1, 12));
    Eigen::VectorXd eigenvalues(n);
    for (int i = 0; i < n; ++i) eigenvalues[i] = rng.UniformUnit() * 10.0;
    const int kind = trial % 4;
    if (kind == 1) eigenvalues[0] = 0.0;                              // singular PSD
    if (kind == 2) eigenvalues[rng.UniformInt(0, n - 1)] = -1e-3 - rng.UniformUnit();
    if (kind == 3) eigenvalues.setZero(), eigenvalues[0] = 5.0;        // rank one
    const Eigen::MatrixXd P = WithEigenvalues(eigenvalues, &rng);
    const double lambda_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues()[0];
    const double largest = P.cwiseAbs().maxCoeff();
    std::string why;
    const bool psd = IsPositiveSemidefinite(Sparse(P), &why);
    if (lambda_min < -1e-6 * largest) {
      EXPECT_FALSE(psd) << "trial " << trial << " λ_min = " << lambda_min;
      EXPECT_NE(why.find("non-positive pivot"), std::string::npos) << why;
      ++rejected;
    } else if (lambda_min > -1e-12 * largest) {
      EXPECT_TRUE(psd) << "trial " << trial << " λ_min = " << lambda_min << ": " << why;
    }
  }
  EXPECT_EQ(rejected, 50);
}

TEST(ConvexityCheck, ShiftSeparatesRoundingNoiseFromCurvature) {
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  P(0, 0) = 1.0;
  P(1, 1) = 1.0;
  P(2, 2) = -1e-12;  // rounding noise of a singular P: accepted
  EXPECT_TRUE(IsPositiveSemidefinite(Sparse(P), nullptr));
  P(2, 2) = -1e-6;  // real negative curvature: rejected
  EXPECT_FALSE(IsPositiveSemidefinite(Sparse(P), nullptr));
  EXPECT_TRUE(IsPositiveSemidefinite(Sparse(Eigen::Matrix3d::Zero()), nullptr));  // an LP
}

TEST(ConvexityCheck, EveryBackendRejectsANonConvexQpAsInvalidInput) {
  // min ½(x₀² − x₁²) s.t. −1 ≤ x ≤ 1 (unbounded below without the box, a saddle with it),
  // and its equality-only twin x₀ + x₁ = 1 for backends without inequality rows.
  QpProblem box;
  box.P = Sparse(Eigen::Vector2d(1.0, -1.0).asDiagonal().toDenseMatrix());
  box.q = Eigen::Vector2d(0.1, 0.2);
  box.A = Sparse(Eigen::Matrix2d::Identity());
  box.l = Eigen::Vector2d::Constant(-1.0);
  box.u = Eigen::Vector2d::Constant(1.0);
  QpProblem equality = box;
  equality.A = Sparse(Eigen::RowVector2d(1.0, 1.0));
  equality.l = equality.u = Eigen::VectorXd::Ones(1);
  for (const std::string& name : QpSolverRegistry().Names()) {
    const auto solver = QpSolverRegistry().Create(name);
    for (const QpProblem* problem : {&box, &equality}) {
      const QpSolution solution = solver->Solve(*problem, QpSettings{});
      EXPECT_EQ(solution.status, Status::kInvalidInput) << name << ": " << solution.message;
      EXPECT_NE(solution.message.find("P is not positive semidefinite"), std::string::npos)
          << name << ": " << solution.message;
    }
  }
}

}  // namespace
}  // namespace trajlab
