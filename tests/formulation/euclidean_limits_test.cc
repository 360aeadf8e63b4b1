// Euclidean velocity / acceleration limits (robot.limits: euclidean; eq. 8 on the norm through
// the inscribed K-gon of solvers/formulation/limit_polygon.h), against independent truth:
//  - the QP's limit rows read back from A, l, u: unit normals, the K half-planes' consecutive
//    intersections on the circle of radius limit, every face at distance limit·cos(π/K);
//  - seeded random diagonal corridors solved with both limit shapes: the Euclidean plan's
//    densely sampled ‖v(t)‖ and ‖a(t)‖ (evaluated by de Casteljau, not from the hulls) stay
//    within the limits, while the per-axis plan of the same problem exceeds v_max in norm;
//  - verification judges the norm (a per-axis plan fails a Euclidean check) and the build
//    rejects boundary states outside the polygon and non-planar problems.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/trajectory_verification.h"
#include "solvers/formulation/bezier_corridor.h"
#include "solvers/formulation/corridor_trajectory_optimizer.h"
#include "solvers/formulation/limit_polygon.h"
#include "solvers/qp/ipm_solver.h"
#include "timealloc/time_allocator_registry.h"

namespace trajlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

AxisAlignedBox Box(double x0, double y0, double x1, double y1) {
  return AxisAlignedBox{Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)};
}

KinematicLimits Limits(double v, double a, LimitNorm norm, int sides = 16) {
  KinematicLimits limits;
  limits.v_max = v;
  limits.a_max = a;
  limits.norm = norm;
  limits.polygon_sides = sides;
  return limits;
}

// A half-plane m·h ≤ b of the hodograph point h (real-time units).
struct HalfPlane {
  Eigen::Vector2d normal;
  double bound = 0.0;
};

// The half-planes that the built QP puts on the order-r hodograph control point i of segment
// 0, read from A, l and u (rows form: x = c − r, so the row's value on c is A·x plus the
// same combination of the reference points) and scaled to real time (× n!/(n−r)! T^(−r)).
std::vector<HalfPlane> ReadLimitRows(const BezierCorridorFormulation& formulation,
                                     const QpProblem& problem, RowLabel::Kind kind, int order,
                                     int point, double duration) {
  const int n = formulation.degree();
  const Eigen::MatrixXd A = Eigen::MatrixXd(problem.A);
  double falling = 1.0;
  for (int s = 0; s < order; ++s) falling *= n - s;
  const double to_real_time = falling / std::pow(duration, order);
  std::vector<HalfPlane> planes;
  for (int row = 0; row < problem.num_constraints(); ++row) {
    const RowLabel& label = formulation.row_labels()[row];
    if (label.kind != kind || label.segment != 0 || label.index != point) continue;
    EXPECT_GE(label.face, 0) << "a Euclidean limit row names its polygon row";
    // Coefficient of c_{point+l} on axis d in Δ^r: (−1)^(r−l) C(r, l); the row is m·Δ^r c.
    Eigen::Vector2d normal;
    for (int d = 0; d < 2; ++d) {
      normal[d] = A(row, BezierCorridorFormulation::PointIndex(2, n, 0, d, point + order));
    }
    double reference = 0.0;  // m·Δ^r r
    Eigen::VectorXd expected_row = Eigen::VectorXd::Zero(A.cols());
    for (int d = 0; d < 2; ++d) {
      double binomial = 1.0;
      for (int l = 0; l <= order; ++l) {
        if (l > 0) binomial = binomial * (order - l + 1) / l;
        const double sign = (order - l) % 2 == 0 ? 1.0 : -1.0;
        expected_row[BezierCorridorFormulation::PointIndex(2, n, 0, d, point + l)] =
            sign * binomial * normal[d];
      }
      reference += normal[d] * formulation.ReferenceDifference(0, d, point, order);
    }
    EXPECT_LE((A.row(row).transpose() - expected_row).cwiseAbs().maxCoeff(), 1e-15)
        << "row " << row << " is m·Δ^" << order << " c_" << point << " on both axes";
    EXPECT_TRUE(std::isfinite(problem.u[row]));
    planes.push_back({normal, (problem.u[row] + reference) * to_real_time});
    if (std::isfinite(problem.l[row])) {
      planes.push_back({-normal, -(problem.l[row] + reference) * to_real_time});
    }
  }
  return planes;
}

// (1) The K-gon rows match their geometry, for even and odd K and both limited orders.
TEST(EuclideanLimits, PolygonRowsAreTheInscribedRegularPolygon) {
  for (int sides : {4, 5, 8, 16, 17, 64}) {
    for (int order : {1, 2}) {
      SCOPED_TRACE("K = " + std::to_string(sides) + ", order " + std::to_string(order));
      BezierCorridorInput input;
      input.boxes = {Box(0.0, 0.0, 4.0, 3.0)};
      input.durations = Eigen::VectorXd::Constant(1, 7.5);
      input.start = Eigen::Vector2d(0.5, 0.4);
      input.goal = Eigen::Vector2d(3.6, 2.7);
      input.limits = Limits(0.3, 0.2, LimitNorm::kEuclidean, sides);
      BezierCorridorFormulation formulation;
      QpProblem problem;
      std::string message;
      ASSERT_EQ(formulation.Build(input, &problem, &message), Status::kSuccess) << message;
      const double limit = order == 1 ? input.limits.v_max : input.limits.a_max;
      const std::vector<HalfPlane> planes = ReadLimitRows(
          formulation, problem, order == 1 ? RowLabel::Kind::kVelocity : RowLabel::Kind::kAcceleration,
          order, 2, input.durations[0]);
      ASSERT_EQ(static_cast<int>(planes.size()), sides);
      // Rows per point: K/2 two-sided for even K, K one-sided for odd K.
      int one_sided = 0;
      for (int row = 0; row < problem.num_constraints(); ++row) {
        const RowLabel& label = formulation.row_labels()[row];
        if (label.segment == 0 && label.index == 2 &&
            label.kind == (order == 1 ? RowLabel::Kind::kVelocity : RowLabel::Kind::kAcceleration)) {
          one_sided += std::isinf(problem.l[row]) ? 1 : 0;
        }
      }
      EXPECT_EQ(one_sided, sides % 2 == 0 ? 0 : sides);
      std::vector<HalfPlane> sorted = planes;
      for (const HalfPlane& p : planes) {
        EXPECT_NEAR(p.normal.norm(), 1.0, 1e-14);
        // Inradius: the distance of every face from the origin.
        EXPECT_NEAR(p.bound, limit * std::cos(kPi / sides), 1e-12 * limit);
      }
      auto angle = [](const HalfPlane& p) { return std::atan2(p.normal.y(), p.normal.x()); };
      std::sort(sorted.begin(), sorted.end(),
                [&](const HalfPlane& a, const HalfPlane& b) { return angle(a) < angle(b); });
      for (int k = 0; k < sides; ++k) {
        const HalfPlane& a = sorted[k];
        const HalfPlane& b = sorted[(k + 1) % sides];
        // Consecutive faces are 2π/K apart ...
        double step = angle(b) - angle(a);
        if (step < 0.0) step += 2.0 * kPi;
        EXPECT_NEAR(step, 2.0 * kPi / sides, 1e-12);
        // ... and meet on the circle of radius limit (the polygon is inscribed in the disc).
        Eigen::Matrix2d M;
        M << a.normal.transpose(), b.normal.transpose();
        const Eigen::Vector2d vertex = M.lu().solve(Eigen::Vector2d(a.bound, b.bound));
        EXPECT_NEAR(vertex.norm(), limit, 1e-12 * limit) << "vertex " << k;
        // The vertices lie at the angles 2kπ/K (on the axes when 4 | K).
        const double vertex_angle = std::atan2(vertex.y(), vertex.x()) * sides / (2.0 * kPi);
        EXPECT_NEAR(vertex_angle, std::round(vertex_angle), 1e-9) << "vertex " << k;
      }
    }
  }
}

// The helper the build-time check uses agrees with the rows: vertices on the boundary, a
// point just beyond the circle outside, the centre of a face at cos(π/K) of the radius.
TEST(EuclideanLimits, PolygonRatioOfVerticesAndFaceMidpoints) {
  for (int sides : {4, 7, 16}) {
    const double radius = 0.25;
    for (int k = 0; k < sides; ++k) {
      const double vertex = 2.0 * kPi * k / sides;
      const Eigen::Vector2d v = radius * Eigen::Vector2d(std::cos(vertex), std::sin(vertex));
      EXPECT_NEAR(LimitPolygonRatio(sides, radius, v), 1.0, 1e-12);
      EXPECT_GT(LimitPolygonRatio(sides, radius, 1.001 * v), 1.0);
      const double middle = (2.0 * k + 1.0) * kPi / sides;
      const Eigen::Vector2d m = radius * Eigen::Vector2d(std::cos(middle), std::sin(middle));
      EXPECT_NEAR(LimitPolygonRatio(sides, radius, m), 1.0 / std::cos(kPi / sides), 1e-12);
    }
  }
}

// ---------------------------------------------------------------- random corridors

// A staircase of overlapping boxes climbing diagonally (+x, +y), seeded: the path between the
// junction centres runs at ~45°, where per-axis limits allow √2 × v_max in norm.
BezierCorridorInput RandomDiagonalCorridor(std::mt19937* rng, const KinematicLimits& limits) {
  std::uniform_real_distribution<double> size(0.8, 1.6);
  std::uniform_real_distribution<double> overlap(0.25, 0.45);
  std::uniform_int_distribution<int> count(2, 5);
  BezierCorridorInput input;
  const int h = count(*rng);
  Eigen::Vector2d low(0.0, 0.0);
  for (int j = 0; j < h; ++j) {
    const Eigen::Vector2d high = low + Eigen::Vector2d(size(*rng), size(*rng));
    input.boxes.push_back(AxisAlignedBox{low, high});
    low = high - Eigen::Vector2d(overlap(*rng), overlap(*rng));
  }
  input.start = input.boxes.front().min + Eigen::Vector2d(0.15, 0.15);
  input.goal = input.boxes.back().max - Eigen::Vector2d(0.15, 0.15);
  // Trapezoidal durations on start, junction centres, goal (the pipeline's allocation).
  Eigen::Matrix2Xd points(2, h + 1);
  points.col(0) = input.start;
  for (int j = 0; j + 1 < h; ++j) {
    points.col(j + 1) = 0.5 * (input.boxes[j].min.cwiseMax(input.boxes[j + 1].min) +
                               input.boxes[j].max.cwiseMin(input.boxes[j + 1].max));
  }
  points.col(h) = input.goal;
  const AllocationResult allocation =
      TimeAllocatorRegistry().Create("trapezoidal")->Allocate(points, limits);
  EXPECT_EQ(allocation.status, Status::kSuccess) << allocation.message;
  input.durations = Eigen::Map<const Eigen::VectorXd>(
      allocation.durations.data(), static_cast<Eigen::Index>(allocation.durations.size()));
  input.limits = limits;
  return input;
}

struct SampledMaxima {
  double speed = 0.0;          // max ‖v(t)‖
  double acceleration = 0.0;   // max ‖a(t)‖
  double axis_speed = 0.0;     // max |v_d(t)|
  double axis_acceleration = 0.0;
};

// Dense samples of the curve itself (de Casteljau on each segment's derivative), 4000 per
// segment, ends included.
SampledMaxima Sample(const BezierTrajectory& trajectory) {
  SampledMaxima m;
  for (const BezierSegment& segment : trajectory.segments()) {
    const int samples = 4000;
    for (int s = 0; s <= samples; ++s) {
      const double t = segment.duration() * s / samples;
      const Eigen::VectorXd v = segment.Evaluate(t, 1);
      const Eigen::VectorXd a = segment.Evaluate(t, 2);
      m.speed = std::max(m.speed, v.norm());
      m.acceleration = std::max(m.acceleration, a.norm());
      m.axis_speed = std::max(m.axis_speed, v.cwiseAbs().maxCoeff());
      m.axis_acceleration = std::max(m.axis_acceleration, a.cwiseAbs().maxCoeff());
    }
  }
  return m;
}

CorridorTrajectoryResult Solve(const BezierCorridorInput& input, bool eliminate) {
  const IpmSolver ipm;
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-9;
  CorridorTrajectoryOptimizerOptions options;
  options.formulation.eliminate_equalities = eliminate;
  options.time_scaling_retry.factor = 1.25;
  options.time_scaling_retry.max_tries = 12;
  return CorridorTrajectoryOptimizer(ipm, settings, options).Optimize(input);
}

TrajectoryVerificationInput VerificationFor(const BezierCorridorInput& input,
                                            const KinematicLimits& limits) {
  TrajectoryVerificationInput check;
  check.limits = limits;
  check.boxes = input.boxes;
  return check;
}

// (2) Euclidean limits hold on the whole sampled curve; per-axis limits on the same
// problems exceed v_max in norm (so the check is not vacuous).
TEST(EuclideanLimits, RandomDiagonalCorridorsKeepTheNormWithinTheLimits) {
  std::mt19937 rng(20240515);
  const double v_max = 0.25;
  const double a_max = 0.25;
  double largest_axis_plan_speed_ratio = 0.0;
  for (int c = 0; c < 6; ++c) {
    const KinematicLimits euclidean = Limits(v_max, a_max, LimitNorm::kEuclidean);
    const KinematicLimits axis = Limits(v_max, a_max, LimitNorm::kAxis);
    BezierCorridorInput input = RandomDiagonalCorridor(&rng, euclidean);
    const std::string name = "case " + std::to_string(c) + " (" +
                             std::to_string(input.num_segments()) + " boxes)";
    for (bool eliminate : {false, true}) {
      SCOPED_TRACE(name + (eliminate ? ", eliminated form" : ", rows form"));
      input.limits = euclidean;
      const CorridorTrajectoryResult e = Solve(input, eliminate);
      ASSERT_EQ(e.status, Status::kSuccess) << e.message;
      const SampledMaxima em = Sample(e.trajectory);
      EXPECT_LE(em.speed, v_max * (1.0 + 1e-9));
      EXPECT_LE(em.acceleration, a_max * (1.0 + 1e-9));
      // Exact verification on the control points judges the norm and passes.
      BezierCorridorInput used = input;
      used.durations = Eigen::Map<const Eigen::VectorXd>(e.durations.data(),
                                                         static_cast<Eigen::Index>(e.durations.size()));
      const TrajectoryVerificationReport report =
          TrajectoryVerifier().Verify(e.trajectory, VerificationFor(used, euclidean));
      std::string why;
      EXPECT_TRUE(PassesVerification(report, VerificationTolerances{}, &why)) << why;
      EXPECT_LE(report.exact.velocity.norm_ratio(), 1.0 + 1e-9);
      EXPECT_LE(report.sampled.velocity.norm_ratio(), report.exact.velocity.norm_ratio() + 1e-12);

      input.limits = axis;
      const CorridorTrajectoryResult p = Solve(input, eliminate);
      ASSERT_EQ(p.status, Status::kSuccess) << p.message;
      const SampledMaxima pm = Sample(p.trajectory);
      EXPECT_LE(pm.axis_speed, v_max * (1.0 + 1e-9));
      EXPECT_LE(pm.axis_acceleration, a_max * (1.0 + 1e-9));
      largest_axis_plan_speed_ratio = std::max(largest_axis_plan_speed_ratio, pm.speed / v_max);
      // The per-axis plan judged against Euclidean limits: reported as violating whenever its
      // sampled speed exceeds v_max (here by the exact hull check first).
      if (pm.speed > v_max * (1.0 + 1e-3)) {
        BezierCorridorInput axis_used = input;
        axis_used.durations = Eigen::Map<const Eigen::VectorXd>(
            p.durations.data(), static_cast<Eigen::Index>(p.durations.size()));
        const TrajectoryVerificationReport judged =
            TrajectoryVerifier().Verify(p.trajectory, VerificationFor(axis_used, euclidean));
        EXPECT_FALSE(PassesVerification(judged, VerificationTolerances{}, &why));
        EXPECT_NE(why.find("Euclidean"), std::string::npos) << why;
        EXPECT_GT(judged.sampled.velocity.norm_ratio(), 1.0 + 1e-3);
      }
      std::cout << "[ case     ] " << name << (eliminate ? " eliminated" : " rows")
                << ": duration euclidean " << e.trajectory.total_duration() << " s (tries "
                << e.tries << "), axis " << p.trajectory.total_duration() << " s (tries "
                << p.tries << "); max ‖v‖/v_max euclidean " << em.speed / v_max << ", axis "
                << pm.speed / v_max << "; max ‖a‖/a_max euclidean " << em.acceleration / a_max
                << ", axis " << pm.acceleration / a_max << "\n";
    }
  }
  EXPECT_GT(largest_axis_plan_speed_ratio, 1.05)
      << "no per-axis plan went faster than v_max in norm: the diagonal corridors do not "
         "exercise the difference";
}

// The same Euclidean problem in the rows and the eliminated forms has the same optimum.
TEST(EuclideanLimits, RowsAndEliminatedFormsAgree) {
  std::mt19937 rng(77);
  for (int c = 0; c < 3; ++c) {
    BezierCorridorInput input =
        RandomDiagonalCorridor(&rng, Limits(0.25, 0.25, LimitNorm::kEuclidean));
    // Durations generous enough that no retry is needed in either form.
    input.durations *= 2.0;
    const CorridorTrajectoryResult rows = Solve(input, false);
    const CorridorTrajectoryResult eliminated = Solve(input, true);
    ASSERT_EQ(rows.status, Status::kSuccess) << rows.message;
    ASSERT_EQ(eliminated.status, Status::kSuccess) << eliminated.message;
    ASSERT_EQ(rows.tries, 0);
    ASSERT_EQ(eliminated.tries, 0);
    EXPECT_NEAR(rows.cost, eliminated.cost, 1e-5 * rows.cost) << "case " << c;
  }
}

// ---------------------------------------------------------------- contract and build checks

TEST(EuclideanLimits, BoundaryStatesOutsideThePolygonAndNonPlanarProblemsAreRejected) {
  BezierCorridorInput input;
  input.boxes = {Box(0.0, 0.0, 4.0, 4.0)};
  input.durations = Eigen::VectorXd::Constant(1, 30.0);
  input.start = Eigen::Vector2d(1.0, 1.0);
  input.goal = Eigen::Vector2d(3.0, 3.0);
  input.limits = Limits(0.25, 0.25, LimitNorm::kEuclidean, 16);
  input.start_derivatives = Eigen::MatrixXd::Zero(2, 3);
  BezierCorridorFormulation formulation;
  QpProblem problem;
  std::string message;
  // (0.2, 0.2): ‖·‖ = 0.283 > 0.25, though each component is within the per-axis limit.
  input.start_derivatives.col(0) = Eigen::Vector2d(0.2, 0.2);
  EXPECT_EQ(formulation.Build(input, &problem, &message), Status::kInfeasible);
  EXPECT_NE(message.find("16-gon"), std::string::npos) << message;
  input.limits.norm = LimitNorm::kAxis;
  EXPECT_EQ(formulation.Build(input, &problem, &message), Status::kSuccess) << message;
  // On a vertex direction (the diagonal, 8 | K) the full limit is allowed ...
  input.limits.norm = LimitNorm::kEuclidean;
  input.start_derivatives.col(0) = 0.2499 * Eigen::Vector2d(1.0, 1.0).normalized();
  EXPECT_EQ(formulation.Build(input, &problem, &message), Status::kSuccess) << message;
  // ... in a face's midpoint direction only cos(π/16) of it.
  const double middle = kPi / 16.0;
  input.start_derivatives.col(0) = 0.249 * Eigen::Vector2d(std::cos(middle), std::sin(middle));
  EXPECT_EQ(formulation.Build(input, &problem, &message), Status::kInfeasible);
  input.start_derivatives.col(0) *= 0.97;
  EXPECT_EQ(formulation.Build(input, &problem, &message), Status::kSuccess) << message;

  BezierCorridorInput three_d;
  three_d.boxes = {AxisAlignedBox{Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(2.0)}};
  three_d.durations = Eigen::VectorXd::Constant(1, 20.0);
  three_d.start = Eigen::Vector3d::Constant(0.5);
  three_d.goal = Eigen::Vector3d::Constant(1.5);
  three_d.limits = Limits(0.25, 0.25, LimitNorm::kEuclidean);
  EXPECT_EQ(formulation.Build(three_d, &problem, &message), Status::kInvalidInput);
  EXPECT_NE(message.find("2-D"), std::string::npos) << message;
  three_d.limits.norm = LimitNorm::kAxis;
  EXPECT_EQ(formulation.Build(three_d, &problem, &message), Status::kSuccess) << message;

  input.start_derivatives.setZero();
  input.limits.polygon_sides = 3;
  EXPECT_EQ(formulation.Build(input, &problem, &message), Status::kInvalidInput);
  EXPECT_NE(message.find("4..1024"), std::string::npos) << message;
}

}  // namespace
}  // namespace trajlab
