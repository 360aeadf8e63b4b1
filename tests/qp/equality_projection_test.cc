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

}  // namespace
}  // namespace trajlab
