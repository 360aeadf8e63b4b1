#include "solvers/qp/equality_projection.h"

#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace trajlab {
namespace {

// A QP with `m_eq` random equality rows and `m_in` inequality rows over n variables.
QpProblem RandomRows(int n, int m_eq, int m_in, std::mt19937* rng, Eigen::MatrixXd* dense_eq) {
  std::normal_distribution<double> normal;
  QpProblem qp;
  qp.P = SparseMatrix(n, n);
  qp.q = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd a(m_eq + m_in, n);
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < n; ++j) a(i, j) = normal(*rng);
  qp.A = a.sparseView();
  qp.l.resize(m_eq + m_in);
  qp.u.resize(m_eq + m_in);
  for (int i = 0; i < m_eq; ++i) qp.l[i] = qp.u[i] = normal(*rng);
  for (int i = m_eq; i < m_eq + m_in; ++i) {
    qp.l[i] = -1.0;
    qp.u[i] = 1.0;
  }
  *dense_eq = a.topRows(m_eq);
  return qp;
}

TEST(EqualityProjection, IsTheMinimumNormCorrectionOntoTheEqualityRows) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 6 + trial % 5, m_eq = 1 + trial % 4;
    Eigen::MatrixXd a_e;
    const QpProblem qp = RandomRows(n, m_eq, 3, &rng, &a_e);
    Eigen::VectorXd x(n);
    for (int j = 0; j < n; ++j) x[j] = normal(rng);
    const Eigen::VectorXd b = qp.u.head(m_eq);
    // Independent truth: the dense orthogonal projection x − A⁺(Ax − b).
    const Eigen::VectorXd expected =
        x - a_e.completeOrthogonalDecomposition().pseudoInverse() * (a_e * x - b);
    Eigen::VectorXd projected = x;
    const EqualityProjection report = ProjectOntoEqualityRows(qp, &projected);
    ASSERT_TRUE(report.applied) << report.message;
    EXPECT_LT((projected - expected).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((a_e * projected - b).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_NEAR(report.residual_before, (a_e * x - b).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(report.step, (projected - x).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(EqualityProjection, LeavesXAloneWithoutEqualityRowsOrWithDependentRows) {
  std::mt19937 rng(3);
  Eigen::MatrixXd a_e;
  const QpProblem no_rows = RandomRows(4, 0, 2, &rng, &a_e);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(4);
  EXPECT_FALSE(ProjectOntoEqualityRows(no_rows, &x).applied);
  EXPECT_EQ(x, Eigen::VectorXd::Ones(4));

  QpProblem repeated = RandomRows(4, 1, 0, &rng, &a_e);  // the same row twice: A_E A_Eᵀ singular
  Eigen::MatrixXd twice(2, 4);
  twice << a_e, a_e;
  repeated.A = twice.sparseView();
  repeated.l = repeated.u = Eigen::Vector2d(repeated.u[0], repeated.u[0]);
  const EqualityProjection report = ProjectOntoEqualityRows(repeated, &x);
  EXPECT_FALSE(report.applied);
  EXPECT_NE(report.message.find("linearly dependent"), std::string::npos) << report.message;
  EXPECT_EQ(x, Eigen::VectorXd::Ones(4));
}

// A random strictly convex P (upper triangle stored) of size n, scaled by `scale`.
SparseMatrix RandomUpperP(int n, double scale, std::mt19937* rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd g(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g(i, j) = normal(*rng);
  const Eigen::MatrixXd p = scale * (g * g.transpose() + Eigen::MatrixXd::Identity(n, n));
  return Eigen::MatrixXd(p.triangularView<Eigen::Upper>()).sparseView();
}

// With multipliers, the step is the objective-metric correction (closed form
// Δx = −H⁻¹A_Eᵀ(A_E H⁻¹ A_Eᵀ)⁻¹ r with H = P + μI when no inequality row is held), it
// leaves the stationarity residual Px + q + Aᵀy changed by −μΔx only, and rows held at their
// bound do not move.
TEST(EqualityProjection, ObjectiveMetricStepKeepsStationarityAndHeldRows) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 8 + trial % 4, m_eq = 1 + trial % 3;
    Eigen::MatrixXd a_e;
    QpProblem qp = RandomRows(n, m_eq, 3, &rng, &a_e);
    qp.P = RandomUpperP(n, trial % 2 == 0 ? 1.0 : 1e6, &rng);
    for (int j = 0; j < n; ++j) qp.q[j] = normal(rng);
    Eigen::VectorXd x(n), y = Eigen::VectorXd::Zero(m_eq + 3);
    for (int j = 0; j < n; ++j) x[j] = normal(rng);
    for (int i = 0; i < m_eq; ++i) y[i] = normal(rng);
    const bool hold = trial % 3 == 0;
    if (hold) {  // the first inequality row sits at its upper bound with a positive multiplier
      qp.u[m_eq] = (qp.A.row(m_eq) * x)(0);
      qp.l[m_eq] = qp.u[m_eq] - 10.0;
      y[m_eq] = 0.7;
    } else {  // inequality rows far from their bounds
      for (int i = m_eq; i < m_eq + 3; ++i) qp.l[i] = -1e6, qp.u[i] = 1e6;
    }
    const Eigen::VectorXd b = qp.u.head(m_eq);
    const Eigen::MatrixXd p_full = Eigen::MatrixXd(qp.P).selfadjointView<Eigen::Upper>();
    auto stationarity = [&](const Eigen::VectorXd& xv, const Eigen::VectorXd& yv) {
      return Eigen::VectorXd(p_full * xv + qp.q + qp.A.transpose() * yv);
    };
    const Eigen::VectorXd before = stationarity(x, y);
    Eigen::VectorXd px = x, py = y;
    const EqualityProjection report = ProjectOntoEqualityRows(qp, &px, &py);
    ASSERT_TRUE(report.applied) << report.message;
    ASSERT_EQ(report.method, "objective_metric");
    const Eigen::VectorXd dx = px - x;
    const double mu = 1e-9 * std::max(1.0, p_full.diagonal().cwiseAbs().maxCoeff());
    EXPECT_LT((a_e * px - b).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + b.cwiseAbs().maxCoeff()));
    EXPECT_LT((stationarity(px, py) - before + mu * dx).cwiseAbs().maxCoeff(),
              1e-9 * (1.0 + before.cwiseAbs().maxCoeff()));
    if (hold) {
      EXPECT_NEAR((qp.A.row(m_eq) * px)(0), qp.u[m_eq], 1e-9);
    } else {
      const Eigen::MatrixXd h = p_full + mu * Eigen::MatrixXd::Identity(n, n);
      const Eigen::MatrixXd h_inv_at = h.ldlt().solve(a_e.transpose());
      const Eigen::VectorXd expected =
          -h_inv_at * (a_e * h_inv_at).ldlt().solve(Eigen::VectorXd(a_e * x - b));
      EXPECT_LT((dx - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.norm()));
      EXPECT_EQ(py.tail(3), y.tail(3));  // no row held: their multipliers stay
    }
  }
}

// A held row that contradicts an equality row (x₀ = 1 against x₀ ≤ 0.5, active): the
// objective-metric system has no exact solution, so the Euclidean projection is applied and
// the multipliers are left alone.
TEST(EqualityProjection, FallsBackToEuclideanWhenHeldRowsContradictTheEqualities) {
  QpProblem qp;
  qp.P = SparseMatrix(2, 2);
  qp.P.insert(0, 0) = 1.0;
  qp.P.insert(1, 1) = 1.0;
  qp.q = Eigen::VectorXd::Zero(2);
  Eigen::MatrixXd a(2, 2);
  a << 1.0, 0.0, 1.0, 0.0;
  qp.A = a.sparseView();
  qp.l = Eigen::Vector2d(1.0, -10.0);
  qp.u = Eigen::Vector2d(1.0, 0.5);
  Eigen::VectorXd x = Eigen::Vector2d(0.5, 2.0), y = Eigen::Vector2d(0.3, 0.2);
  const EqualityProjection report = ProjectOntoEqualityRows(qp, &x, &y);
  ASSERT_TRUE(report.applied) << report.message;
  EXPECT_EQ(report.method, "euclidean");
  EXPECT_NEAR(x[0], 1.0, 1e-14);
  EXPECT_EQ(x[1], 2.0);
  EXPECT_EQ(y, Eigen::Vector2d(0.3, 0.2));
}

}  // namespace
}  // namespace trajlab
