#include "core/bezier.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "core/bezier_trajectory.h"
#include "core/polynomial_trajectory.h"

namespace trajlab {
namespace {

Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937* rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = u(*rng);
  return m;
}

// Monomial coefficients of C(n,i)(1−τ)^(n−i) τ^i by repeated polynomial multiplication.
std::vector<double> ExpandBernstein(int n, int i) {
  std::vector<double> poly{1.0};
  auto multiply = [&poly](double c0, double c1) {  // poly · (c0 + c1 τ)
    std::vector<double> out(poly.size() + 1, 0.0);
    for (std::size_t k = 0; k < poly.size(); ++k) {
      out[k] += c0 * poly[k];
      out[k + 1] += c1 * poly[k];
    }
    poly = out;
  };
  for (int m = 0; m < n - i; ++m) multiply(1.0, -1.0);
  for (int m = 0; m < i; ++m) multiply(0.0, 1.0);
  double binomial = 1.0;
  for (int m = 1; m <= i; ++m) binomial = binomial * (n - i + m) / m;
  for (double& c : poly) c *= binomial;
  return poly;
}

TEST(Bezier, BinomialsAreExactIntegers) {
  EXPECT_EQ(Binomial(10, 5), 252.0);
  EXPECT_EQ(Binomial(7, 0), 1.0);
  EXPECT_EQ(Binomial(7, 7), 1.0);
  EXPECT_EQ(Binomial(40, 20), 137846528820.0);
  EXPECT_EQ(Binomial(56, 28), 7648690600760440.0);
  EXPECT_EQ(Binomial(5, 6), 0.0);
  EXPECT_EQ(Binomial(5, -1), 0.0);
}

TEST(Bezier, ConversionMatricesAreEquationSixExactly) {
  for (int n = 0; n <= 12; ++n) {
    const Eigen::MatrixXd M = BernsteinToMonomialMatrix(n);
    for (int i = 0; i <= n; ++i) {
      const std::vector<double> expanded = ExpandBernstein(n, i);  // column i of M
      for (int row = 0; row <= n; ++row) EXPECT_EQ(M(row, i), expanded[row]) << n << " " << i;
    }
    const Eigen::MatrixXd Minv = MonomialToBernsteinMatrix(n);
    const double error = (M * Minv - Eigen::MatrixXd::Identity(n + 1, n + 1)).cwiseAbs().maxCoeff();
    EXPECT_LT(error, 1e-12) << "degree " << n;
    EXPECT_LT((Minv * M - Eigen::MatrixXd::Identity(n + 1, n + 1)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Bezier, DeCasteljauEqualsTheBernsteinSumAndTheMonomialForm) {
  std::mt19937 rng(5);
  for (int n = 0; n <= 10; ++n) {
    const BezierSegment seg(RandomMatrix(2, n + 1, &rng), 1.7);
    const Eigen::MatrixXd mono = seg.MonomialCoefficients();
    for (double tau : {0.0, 0.1, 0.5, 0.77, 1.0}) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      Eigen::Vector2d horner = Eigen::Vector2d::Zero();
      for (int i = 0; i <= n; ++i) {
        sum += seg.control_points().col(i) * Binomial(n, i) * std::pow(1 - tau, n - i) *
               std::pow(tau, i);
        horner += mono.col(i) * std::pow(tau, i);
      }
      const Eigen::VectorXd value = seg.EvaluateNormalized(tau);
      EXPECT_LT((value - sum).cwiseAbs().maxCoeff(), 1e-13);
      EXPECT_LT((value - horner).cwiseAbs().maxCoeff(), 1e-11);
      EXPECT_LT((seg.Evaluate(tau * 1.7) - value).cwiseAbs().maxCoeff(), 1e-15);
    }
    // End-point interpolation.
    EXPECT_LT((seg.EvaluateNormalized(0.0) - seg.control_points().col(0)).norm(), 1e-15);
    EXPECT_LT((seg.EvaluateNormalized(1.0) - seg.control_points().col(n)).norm(), 1e-15);
  }
}

TEST(Bezier, HodographIsTheDerivativeOfTheCurve) {
  std::mt19937 rng(9);
  for (int n = 1; n <= 9; ++n) {
    const double T = 0.5 + 0.3 * n;
    const BezierSegment seg(RandomMatrix(3, n + 1, &rng), T);
    const BezierSegment velocity = seg.Hodograph();
    ASSERT_EQ(velocity.degree(), n - 1);
    EXPECT_DOUBLE_EQ(velocity.duration(), T);
    // The monomial route: the polynomial derivative of the converted segment.
    const PolynomialTrajectory poly({T}, {seg.MonomialCoefficients()});
    const double h = 1e-6 * T;
    for (double s : {0.1 * T, 0.5 * T, 0.93 * T}) {
      const Eigen::VectorXd v = velocity.EvaluateNormalized(s / T);
      const Eigen::VectorXd fd = (seg.Evaluate(s + h) - seg.Evaluate(s - h)) / (2 * h);
      EXPECT_LT((v - fd).cwiseAbs().maxCoeff(), 1e-6 * (1 + v.cwiseAbs().maxCoeff()));
      for (int r = 1; r <= n + 1; ++r) {
        const Eigen::VectorXd exact = poly.Evaluate(s, r);
        const Eigen::VectorXd bez = seg.Evaluate(s, r);
        EXPECT_LT((bez - exact).cwiseAbs().maxCoeff(), 1e-9 * (1 + exact.cwiseAbs().maxCoeff()))
            << "degree " << n << " order " << r;
      }
    }
  }
  // Degree 0: the hodograph is zero.
  const BezierSegment point(Eigen::MatrixXd::Constant(2, 1, 3.0), 2.0);
  EXPECT_EQ(point.Hodograph().control_points(), Eigen::MatrixXd::Zero(2, 1));
}

TEST(Bezier, HodographControlPointsFollowTheFormula) {
  Eigen::MatrixXd p(1, 4);
  p << 0.0, 1.0, 3.0, 2.0;
  const BezierSegment d = BezierSegment(p, 2.0).Hodograph();
  // n (p[i+1] − p[i]) / T = 3/2 · (1, 2, −1).
  Eigen::MatrixXd expected(1, 3);
  expected << 1.5, 3.0, -1.5;
  EXPECT_LT((d.control_points() - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Bezier, BoundingBoxContainsTheCurve) {
  std::mt19937 rng(13);
  for (int n = 1; n <= 8; ++n) {
    const BezierSegment seg(RandomMatrix(2, n + 1, &rng, 5.0), 1.0);
    const AxisAlignedBox box = seg.BoundingBox();
    for (int d = 0; d < 2; ++d) {
      EXPECT_EQ(box.min[d], seg.control_points().row(d).minCoeff());
      EXPECT_EQ(box.max[d], seg.control_points().row(d).maxCoeff());
    }
    for (int s = 0; s <= 200; ++s) {
      EXPECT_TRUE(box.Contains(seg.EvaluateNormalized(s / 200.0), 1e-12));
    }
  }
  AxisAlignedBox box{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)};
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(1, 0.5)));
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(1.01, 0.5)));
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(1.01, 0.5), 0.02));
  EXPECT_FALSE(box.Contains(Eigen::Vector3d(0.5, 0.5, 0.5)));
}

TEST(Bezier, TrajectoryRoundTripsThroughThePolynomialForm) {
  // Storing the monomial coefficients a = M p in doubles rounds each a_i by u|a_i| with
  // |a_i| ≤ C(n,i) 2^i ‖p‖∞, and M⁻¹ maps that back to at most u (3^n + 1) ‖p‖∞: no
  // double-precision monomial storage can do better in the worst case. Measured with exact
  // rational arithmetic (only the rounding of a): worst 7.6e-13 at n = 9 and 1.6e-12 at
  // n = 10 over 400 random p. So: 1e-12 for n ≤ 9, the proven bound at n = 10, and 1e-12
  // for the median at n = 10.
  std::mt19937 rng(17);
  constexpr double kUnitRoundoff = 1.1102230246251565e-16;
  for (int n = 0; n <= 10; ++n) {
    std::vector<double> errors;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<BezierSegment> segments;
      for (int j = 0; j < 4; ++j) {
        Eigen::MatrixXd p = RandomMatrix(2, n + 1, &rng, 10.0);
        if (trial == 0) {  // alternating control points: the worst cancellation in eq. 6
          for (int i = 0; i <= n; ++i) p.col(i).setConstant(i % 2 ? -1.0 : 1.0);
        }
        segments.emplace_back(p, 0.1 + j);
      }
      const BezierTrajectory bezier(segments);
      const PolynomialTrajectory poly = bezier.ToPolynomial();
      const BezierTrajectory back = BezierTrajectory::FromPolynomial(poly);
      const PolynomialTrajectory poly_back = back.ToPolynomial();
      ASSERT_EQ(back.num_segments(), 4);
      for (int j = 0; j < 4; ++j) {
        const Eigen::MatrixXd& p = bezier.segment(j).control_points();
        const double scale = p.cwiseAbs().maxCoeff();
        const double error = (back.segment(j).control_points() - p).cwiseAbs().maxCoeff() / scale;
        errors.push_back(error);
        EXPECT_LE(error, n <= 9 ? 1e-12 : (std::pow(3.0, n) + 2.0) * kUnitRoundoff)
            << "degree " << n;
        const Eigen::MatrixXd& a = poly.coefficients(j);
        EXPECT_LE((poly_back.coefficients(j) - a).cwiseAbs().maxCoeff(),
                  1e-12 * a.cwiseAbs().maxCoeff());
        EXPECT_EQ(back.segment(j).duration(), bezier.segment(j).duration());
      }
      // Same curve evaluated both ways.
      for (double t : {0.05, 1.0, 2.2, 4.3}) {
        const Eigen::VectorXd a = bezier.Evaluate(t);
        EXPECT_LT((a - poly.Evaluate(t)).cwiseAbs().maxCoeff(), 1e-10 * (1 + a.norm()));
        EXPECT_LT((bezier.Evaluate(t, 1) - poly.Evaluate(t, 1)).cwiseAbs().maxCoeff(),
                  1e-9 * (1 + poly.Evaluate(t, 1).norm()));
      }
    }
    std::sort(errors.begin(), errors.end());
    EXPECT_LE(errors[errors.size() / 2], 1e-12) << "median, degree " << n;
    if (n == 10) {
      std::ostringstream worst;
      worst << std::scientific << errors.back();
      RecordProperty("worst_round_trip_error_degree_10", worst.str());
    }
  }
}

TEST(Bezier, TrajectoryBoxesAndLookup) {
  Eigen::MatrixXd p0(2, 2), p1(2, 2);
  p0 << 0, 1, 0, 0;
  p1 << 1, 1, 0, 2;
  const BezierTrajectory traj({BezierSegment(p0, 1.0), BezierSegment(p1, 2.0)});
  EXPECT_DOUBLE_EQ(traj.total_duration(), 3.0);
  EXPECT_EQ(traj.SegmentAt(1.0), 1);
  EXPECT_LT((traj.Evaluate(2.0) - Eigen::Vector2d(1, 1)).norm(), 1e-15);
  EXPECT_LT((traj.Evaluate(0.5, 1) - Eigen::Vector2d(1, 0)).norm(), 1e-15);
  const std::vector<AxisAlignedBox> boxes = traj.BoundingBoxes();
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_EQ(boxes[1].min, Eigen::Vector2d(1, 0));
  EXPECT_EQ(boxes[1].max, Eigen::Vector2d(1, 2));
  EXPECT_THROW(BezierSegment(p0, 0.0), std::invalid_argument);
  EXPECT_THROW(BezierTrajectory(std::vector<BezierSegment>{}), std::invalid_argument);
}

}  // namespace
}  // namespace trajlab
