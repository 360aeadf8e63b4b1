// The `bezier_corridor` formulation (paper §2.3, eqs. 5–12), its optimiser with the
// infeasibility report and time-scaling retry, and the trajectory verification, each against
// an independent truth: Gauss–Legendre quadrature of the cost, the paper's scaled-variable QP
// built here from its equations with the eq. 6 matrices, closed-form trajectories, the
// min_snap trajectory that leaves an L-shaped corridor, and whole pipelines on home maps and
// turtlebot3_world solved by two unrelated backends (admm, ipopt).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/support/gauss_legendre.h"
#include <nlohmann/json.hpp>

#include "bench/commands/corridor_command.h"
#include "core/bezier.h"
#include "core/distance_field.h"
#include "core/home_generator.h"
#include "core/inflation.h"
#include "core/map_io/load_map.h"
#include "core/polynomial_trajectory.h"
#include "core/trajectory_verification.h"
#include "frontends/corridor/box_inflation.h"
#include "frontends/search/astar.h"
#include "solvers/formulation/bezier_corridor.h"
#include "solvers/formulation/corridor_trajectory_optimizer.h"
#include "solvers/formulation/min_snap.h"
#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/ipopt_solver.h"
#include "solvers/qp/kkt_solver.h"
#include "solvers/qp/nlopt_solver.h"
#include "timealloc/time_allocator_registry.h"

namespace trajlab {
namespace {

// ---------------------------------------------------------------- independent helpers


// ∫_0^T ‖E^(k)(t)‖² dt of a Bezier segment by quadrature of its de Casteljau derivative.
double QuadratureEnergy(const BezierSegment& segment, int order) {
  std::vector<double> nodes;
  std::vector<double> weights;
  GaussLegendreUnit(segment.degree() + 2, &nodes, &weights);
  double sum = 0.0;
  for (std::size_t q = 0; q < nodes.size(); ++q) {
    const Eigen::VectorXd value = segment.Evaluate(nodes[q] * segment.duration(), order);
    sum += weights[q] * value.squaredNorm();
  }
  return sum * segment.duration();
}

AxisAlignedBox Box(double x0, double y0, double x1, double y1) {
  return AxisAlignedBox{Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)};
}

KinematicLimits Limits(double v, double a) {
  KinematicLimits limits;
  limits.v_max = v;
  limits.a_max = a;
  return limits;
}

// The L-shaped corridor: a narrow horizontal strip, then a narrow vertical one.
BezierCorridorInput LShape(double duration0, double duration1) {
  BezierCorridorInput input;
  input.boxes = {Box(0.0, 0.0, 3.2, 0.4), Box(2.8, 0.0, 3.2, 4.0)};
  input.durations = Eigen::Vector2d(duration0, duration1);
  input.start = Eigen::Vector2d(0.2, 0.2);
  input.goal = Eigen::Vector2d(3.0, 3.8);
  input.limits = Limits(0.5, 0.5);
  return input;
}

Eigen::MatrixXd RestState(const Eigen::Vector2d& position, int order) {
  Eigen::MatrixXd state = Eigen::MatrixXd::Zero(2, order + 1);
  state.col(0) = position;
  return state;
}

TrajectoryVerificationInput VerificationFor(const BezierCorridorInput& input,
                                            const DistanceField* field = nullptr) {
  TrajectoryVerificationInput check;
  check.limits = input.limits;
  check.boxes = input.boxes;
  check.field = field;
  check.start_state = RestState(input.start, input.options.boundary_order);
  check.end_state = RestState(input.goal, input.options.boundary_order);
  return check;
}

QpSettings TightSettings() {
  QpSettings settings;
  settings.eps_abs = 1e-7;
  settings.eps_rel = 1e-7;
  return settings;
}

// ---------------------------------------------------------------- Hessian

TEST(BernsteinEnergyHessian, MatchesQuadratureForRandomControlPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int n : {4, 5, 7, 9}) {
    for (int k = 1; k <= std::min(n, 4); ++k) {
      for (double T : {0.3, 1.0, 4.5}) {
        Eigen::MatrixXd points(1, n + 1);
        for (int i = 0; i <= n; ++i) points(0, i) = u(rng);
        const BezierSegment segment(points, T);
        const Eigen::VectorXd c = points.row(0).transpose();
        const double exact = c.dot(BernsteinEnergyHessian(n, k, T) * c);
        EXPECT_NEAR(exact, QuadratureEnergy(segment, k), 1e-10 * std::abs(exact) + 1e-12)
            << "n=" << n << " k=" << k << " T=" << T;
      }
    }
  }
}

// The built QP's objective at a random x, times objective_scale, is the quadrature cost of
// the recovered trajectory (so the reference offsets and the normalisation are exact).
TEST(BezierCorridorFormulation, ObjectiveOfRandomVectorIsQuadratureCost) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int form = 0; form < 4; ++form) {
    const bool normalize = form % 2 == 0;
    BezierCorridorInput input = LShape(3.0, 5.0);
    input.boxes.push_back(Box(2.5, 3.5, 5.0, 4.0));
    input.durations = Eigen::Vector3d(3.0, 0.7, 5.0);
    input.goal = Eigen::Vector2d(4.8, 3.7);
    input.options.normalize_objective = normalize;
    input.options.eliminate_equalities = form >= 2;
    BezierCorridorFormulation formulation;
    QpProblem problem;
    std::string message;
    ASSERT_EQ(formulation.Build(input, &problem, &message), Status::kSuccess) << message;
    Eigen::VectorXd x(problem.num_variables());
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = u(rng);
    BezierTrajectory trajectory;
    ASSERT_EQ(formulation.Recover(x, &trajectory, &message), Status::kSuccess) << message;
    double quadrature = 0.0;
    for (const BezierSegment& segment : trajectory.segments()) {
      quadrature += QuadratureEnergy(segment, 4);
    }
    const double cost = problem.Objective(x) * formulation.objective_scale();
    EXPECT_EQ(formulation.eliminated(), input.options.eliminate_equalities);
    EXPECT_NEAR(cost, quadrature, 1e-9 * quadrature) << "form " << form;
    if (!normalize) {
      EXPECT_EQ(formulation.objective_scale(), 1.0);
    }
  }
}

// With eliminate_equalities, ANY variable vector gives a trajectory that meets the boundary
// states (here not at rest) and is continuous up to jerk at every joint, measured by the
// verifier's own evaluation of the recovered curve. No equality row is left, and only the
// points no equality determines are variables (n = 7, b = c = 3: points 4..7 of every
// segment but the last).
TEST(BezierCorridorFormulation, EliminationMakesBoundaryAndContinuityExact) {
  BezierCorridorInput input = LShape(3.0, 5.0);
  input.boxes.push_back(Box(2.5, 3.5, 5.0, 4.0));
  input.durations = Eigen::Vector3d(3.0, 0.7, 5.0);  // ρ = 0.23 and 7.1 at the joints
  input.goal = Eigen::Vector2d(4.8, 3.7);
  input.start_derivatives = Eigen::MatrixXd(2, 3);
  input.start_derivatives << 0.05, 0.01, -0.02, 0.02, -0.01, 0.03;
  input.end_derivatives = Eigen::MatrixXd(2, 3);
  input.end_derivatives << -0.03, 0.02, 0.01, 0.01, 0.0, -0.04;
  input.options.eliminate_equalities = true;
  BezierCorridorFormulation formulation;
  QpProblem problem;
  std::string message;
  ASSERT_EQ(formulation.Build(input, &problem, &message), Status::kSuccess) << message;
  ASSERT_TRUE(formulation.eliminated());
  // Free: segment 0 points 4..7, segment 1 points 4..7, segment 2 none (0..3 eliminated,
  // 4..7 fixed by the goal state), per axis.
  EXPECT_EQ(problem.num_variables(), 2 * 2 * 4);
  for (const RowLabel& label : formulation.row_labels()) EXPECT_FALSE(label.is_equality());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::MatrixXd start_state(2, 4), end_state(2, 4);
  start_state << input.start, input.start_derivatives;
  end_state << input.goal, input.end_derivatives;
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd x(problem.num_variables());
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = u(rng);
    BezierTrajectory trajectory;
    ASSERT_EQ(formulation.Recover(x, &trajectory, &message), Status::kSuccess) << message;
    TrajectoryVerificationInput check;
    check.start_state = start_state;
    check.end_state = end_state;
    TrajectoryVerificationOptions options;
    options.sampled = false;
    const TrajectoryVerificationReport report = TrajectoryVerifier(options).Verify(trajectory, check);
    ASSERT_EQ(report.status, Status::kSuccess) << report.message;
    ASSERT_EQ(report.max_jump.size(), 4);
    // Jerk of a 0.7 s segment is ~n³/T³ × point offsets ~ 1e3: rounding-level jumps.
    for (int r = 0; r < 4; ++r) EXPECT_LE(report.max_jump[r], 1e-9) << "order " << r;
    // (the end jerk of a 5 s segment is n!/(n−3)!/T³ × a 4-term difference of ~5 m values)
    EXPECT_LE(report.start_error.maxCoeff(), 1e-10);
    EXPECT_LE(report.end_error.maxCoeff(), 1e-10);
  }
}

// ---------------------------------------------------------------- rows

// Every row, evaluated at the control points of a recovered trajectory, is the quantity its
// label names (position, hodograph control point, boundary derivative, joint jump), scaled
// as documented.
TEST(BezierCorridorFormulation, RowsMeanWhatTheirLabelsSay) {
  BezierCorridorInput input = LShape(2.0, 3.0);
  input.options.eliminate_equalities = false;  // every point is a variable, x = c − r
  input.start_derivatives = Eigen::MatrixXd::Zero(2, 3);
  input.start_derivatives(0, 0) = 0.1;  // start velocity x
  BezierCorridorFormulation formulation;
  QpProblem problem;
  std::string message;
  ASSERT_EQ(formulation.Build(input, &problem, &message), Status::kSuccess) << message;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Eigen::VectorXd x(problem.num_variables());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = u(rng);
  BezierTrajectory trajectory;
  ASSERT_EQ(formulation.Recover(x, &trajectory, &message), Status::kSuccess);
  const Eigen::VectorXd Ax = problem.A * x;
  const int n = 7;
  for (int row = 0; row < problem.num_constraints(); ++row) {
    const RowLabel& label = formulation.row_labels()[row];
    // Ax − l (= Ax − u for equalities) plus the value of the bound the row was written for.
    const BezierSegment& segment = trajectory.segment(label.segment);
    const double T = segment.duration();
    double expected = 0.0;   // the row's value in the units documented in the header
    double offset = 0.0;     // what the row's lower bound subtracts
    switch (label.kind) {
      case RowLabel::Kind::kCorridor:
        expected = segment.control_points()(label.axis, label.index);
        offset = input.boxes[label.segment].min[label.axis];
        if (label.index == n && label.segment + 1 < input.num_segments()) {  // junction row
          offset = std::max(offset, input.boxes[label.segment + 1].min[label.axis]);
        }
        EXPECT_FALSE(label.index == 0 && label.segment > 0) << "joint point has one row";
        break;
      case RowLabel::Kind::kVelocity: {
        const BezierSegment v = segment.Derivative(1);
        expected = v.control_points()(label.axis, label.index) * T / n;
        offset = -input.limits.v_max * T / n;
        break;
      }
      case RowLabel::Kind::kAcceleration: {
        const BezierSegment a = segment.Derivative(2);
        expected = a.control_points()(label.axis, label.index) * T * T / (n * (n - 1));
        offset = -input.limits.a_max * T * T / (n * (n - 1));
        break;
      }
      case RowLabel::Kind::kStart:
      case RowLabel::Kind::kEnd: {
        const double t = label.kind == RowLabel::Kind::kStart ? 0.0 : T;
        const int r = label.index;
        const double given = r == 0 ? (label.kind == RowLabel::Kind::kStart ? input.start
                                                                            : input.goal)[label.axis]
                                    : (label.kind == RowLabel::Kind::kStart
                                           ? input.StartDerivatives()
                                           : input.EndDerivatives())(label.axis, r - 1);
        const double factor = std::pow(T, r) / FallingFactorial(n, r);
        expected = segment.Evaluate(t, r)[label.axis] * factor;
        offset = given * factor;
        break;
      }
      case RowLabel::Kind::kContinuity: {
        const BezierSegment& next = trajectory.segment(label.segment + 1);
        const int r = label.index;
        const double reference = std::min(T, next.duration());
        const double jump = segment.Evaluate(T, r)[label.axis] - next.Evaluate(0.0, r)[label.axis];
        expected = jump * std::pow(reference, r) / FallingFactorial(n, r);
        break;
      }
      default:
        FAIL() << "unexpected row kind";
    }
    EXPECT_NEAR(Ax[row] - problem.l[row], expected - offset, 1e-11)
        << "row " << row << ": " << DescribeRow(label);
  }
}

// ---------------------------------------------------------------- equivalence

// The paper's form (eqs. 7–10, 12) in its own scaled variables d with c = m_j·d, m_j = T_j:
// built here from the equations with dense matrices and the eq. 6 basis change, then solved.
struct PaperForm {
  QpProblem problem;
  int n = 7;
};

PaperForm BuildPaperForm(const BezierCorridorInput& input) {
  const int n = input.options.degree;
  const int k = input.options.derivative_order;
  const int h = input.num_segments();
  const int D = input.dimension();
  const int N = h * D * (n + 1);
  auto index = [&](int j, int d, int i) { return (j * D + d) * (n + 1) + i; };
  // Cost: ∫(d/dt)^k (m d(τ))² dt = m^(3−2k) ∫ (d^(k)(τ))² dτ, in the Bernstein basis via
  // eq. 6: Mᵀ H_monomial(T = 1) M.
  const Eigen::MatrixXd M = BernsteinToMonomialMatrix(n);
  const Eigen::MatrixXd unit = M.transpose() * MonomialEnergyHessian(n, k, 1.0) * M;
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(N, N);
  for (int j = 0; j < h; ++j) {
    const double m = input.durations[j];
    for (int d = 0; d < D; ++d) {
      P.block(index(j, d, 0), index(j, d, 0), n + 1, n + 1) = 2.0 * std::pow(m, 3 - 2 * k) * unit;
    }
  }
  // d^{r,i} = n!/(n−r)! Δ^r d_i as explicit rows (eq. 9, second line, accumulated).
  auto hodograph_row = [&](int j, int d, int r, int i) {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(N);
    for (int l = 0; l <= r; ++l) {
      row[index(j, d, i + l)] += ((r - l) % 2 ? -1.0 : 1.0) * Binomial(r, l) * FallingFactorial(n, r);
    }
    return row;
  };
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> lower, upper;
  auto add = [&](const Eigen::RowVectorXd& row, double lo, double hi) {
    rows.push_back(row);
    lower.push_back(lo);
    upper.push_back(hi);
  };
  const double v = input.limits.v_max;
  const double a = input.limits.a_max;
  for (int j = 0; j < h; ++j) {
    const double m = input.durations[j];
    for (int d = 0; d < D; ++d) {
      for (int i = 0; i <= n; ++i) {  // eq. 7: δ⁻ ≤ d^{0,i} m ≤ δ⁺
        add(hodograph_row(j, d, 0, i) * m, input.boxes[j].min[d], input.boxes[j].max[d]);
      }
      for (int i = 0; i < n; ++i) add(hodograph_row(j, d, 1, i), -v, v);  // eq. 8, velocity
      for (int i = 0; i + 1 < n; ++i) {                                   // eq. 8, acceleration
        add(hodograph_row(j, d, 2, i) / m, -a, a);
      }
    }
  }
  const int b = input.options.boundary_order;
  for (int d = 0; d < D; ++d) {  // eq. 9: d^{r,·} m^(1−r) = g^(r) at both ends
    for (int r = 0; r <= b; ++r) {
      const double m0 = input.durations[0];
      const double mh = input.durations[h - 1];
      const double g0 = r == 0 ? input.start[d] : 0.0;
      const double gh = r == 0 ? input.goal[d] : 0.0;
      add(hodograph_row(0, d, r, 0) * std::pow(m0, 1 - r), g0, g0);
      add(hodograph_row(h - 1, d, r, n - r) * std::pow(mh, 1 - r), gh, gh);
    }
  }
  for (int j = 0; j + 1 < h; ++j) {  // eq. 10
    for (int d = 0; d < D; ++d) {
      for (int r = 0; r <= input.options.continuity_order; ++r) {
        add(hodograph_row(j, d, r, n - r) * std::pow(input.durations[j], 1 - r) -
                hodograph_row(j + 1, d, r, 0) * std::pow(input.durations[j + 1], 1 - r),
            0.0, 0.0);
      }
    }
  }
  Eigen::MatrixXd A(rows.size(), N);
  for (std::size_t r = 0; r < rows.size(); ++r) A.row(r) = rows[r];
  PaperForm form;
  form.n = n;
  form.problem.P = P.triangularView<Eigen::Upper>().toDenseMatrix().sparseView();
  form.problem.q = Eigen::VectorXd::Zero(N);
  form.problem.A = A.sparseView();
  form.problem.l = Eigen::Map<Eigen::VectorXd>(lower.data(), lower.size());
  form.problem.u = Eigen::Map<Eigen::VectorXd>(upper.data(), upper.size());
  return form;
}

TEST(BezierCorridorFormulation, SameOptimumAsThePapersScaledForm) {
  // The first durations of a 1.2× ladder at which the QP is feasible: there the limits are
  // active around the corner (checked below), so eqs. 7–8 are exercised.
  BezierCorridorInput input = LShape(4.0, 5.0);
  auto ipopt = MakeIpoptSolver();
  CorridorTrajectoryOptimizerOptions options;
  options.time_scaling_retry.factor = 1.2;
  options.time_scaling_retry.max_tries = 30;
  CorridorTrajectoryOptimizer optimizer(*ipopt, TightSettings(), options);
  const CorridorTrajectoryResult ours = optimizer.Optimize(input);
  ASSERT_EQ(ours.status, Status::kSuccess)
      << ours.message << " r_p " << ours.qp.residuals.primal << " r_d " << ours.qp.residuals.dual;
  ASSERT_GT(ours.tries, 0);
  input.durations = Eigen::Vector2d(ours.durations[0], ours.durations[1]);

  const PaperForm paper = BuildPaperForm(input);
  const QpSolution paper_solution = ipopt->Solve(paper.problem, TightSettings());
  // The paper's scaled variables make a worse-conditioned QP (its cost carries m^(3−2k));
  // Ipopt may end a little above the tight tolerance there, which is still far below the
  // comparison's tolerances.
  ASSERT_TRUE(paper_solution.status == Status::kSuccess ||
              (paper_solution.status == Status::kApproximate &&
               paper_solution.residuals.primal < 1e-6))
      << paper_solution.message << " r_p " << paper_solution.residuals.primal << " r_d "
      << paper_solution.residuals.dual << " objective " << paper_solution.objective;

  // c = m_j d: the same control points, and the same real-time cost.
  const int n = 7;
  for (int j = 0; j < 2; ++j) {
    for (int d = 0; d < 2; ++d) {
      for (int i = 0; i <= n; ++i) {
        const double c = input.durations[j] * paper_solution.x[(j * 2 + d) * (n + 1) + i];
        EXPECT_NEAR(ours.trajectory.segment(j).control_points()(d, i), c, 1e-5)
            << "segment " << j << " axis " << d << " point " << i;
      }
    }
  }
  EXPECT_NEAR(ours.cost, paper_solution.objective, 1e-5 * paper_solution.objective);
  // The eliminated form (eqs. 9–10 by construction) reaches the same optimum.
  {
    CorridorTrajectoryOptimizerOptions eliminated;
    eliminated.formulation.eliminate_equalities = true;
    const CorridorTrajectoryResult other =
        CorridorTrajectoryOptimizer(*ipopt, TightSettings(), eliminated).Optimize(input);
    ASSERT_EQ(other.status, Status::kSuccess) << other.message;
    ASSERT_EQ(other.tries, 0);
    EXPECT_LT(other.num_variables, ours.num_variables);
    EXPECT_NEAR(other.cost, paper_solution.objective, 1e-5 * paper_solution.objective);
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE((other.trajectory.segment(j).control_points() -
                 ours.trajectory.segment(j).control_points()).cwiseAbs().maxCoeff(), 1e-5);
    }
  }
  // The limits are really active (otherwise the test would not exercise eqs. 7–8).
  TrajectoryVerifier verifier;
  const TrajectoryVerificationReport report = verifier.Verify(ours.trajectory, VerificationFor(input));
  EXPECT_GT(std::max(report.exact.velocity.axis_ratio(), report.exact.acceleration.axis_ratio()),
            0.999);
}

// One box, degree 7, rest to rest: every control point is fixed by the boundary rows, so in the
// eliminated form every velocity row is checked at build. Too short a duration violates them,
// and since their bound v·T/n grows with T the build infeasibility is retried like a QP one
// (it was reported as geometric and never retried); the rows form agrees on the tries.
TEST(CorridorTrajectoryOptimizer, BuildInfeasibilityOfLimitRowsIsRetried) {
  BezierCorridorInput input;
  input.boxes = {Box(0.0, 0.0, 3.0, 1.5)};
  input.start = Eigen::Vector2d(0.5, 0.5);
  input.goal = Eigen::Vector2d(2.5, 1.0);
  input.durations = Eigen::VectorXd::Constant(1, 2.0);  // 2.06 m in 2 s: far above 0.25 m/s
  input.limits = Limits(0.25, 0.25);
  KktSolver kkt;
  auto ipopt = MakeIpoptSolver();
  int tries[2] = {-1, -1};
  for (const bool eliminate : {true, false}) {
    CorridorTrajectoryOptimizerOptions options;
    options.formulation.eliminate_equalities = eliminate;
    options.time_scaling_retry.max_tries = 12;
    const QpSolver& solver = eliminate ? static_cast<const QpSolver&>(kkt) : *ipopt;
    const CorridorTrajectoryResult result =
        CorridorTrajectoryOptimizer(solver, QpSettings{}, options).Optimize(input);
    ASSERT_EQ(result.status, Status::kSuccess) << "eliminate " << eliminate << ": " << result.message;
    EXPECT_GT(result.tries, 0);
    tries[eliminate ? 0 : 1] = result.tries;
  }
  EXPECT_EQ(tries[0], tries[1]);
}

// ---------------------------------------------------------------- L-shaped corridor

TEST(BezierCorridorFormulation, StaysInLShapedCorridorWhereMinSnapLeavesIt) {
  // Durations at which the corridor QP is feasible (found by the retry); the min_snap path's
  // shape depends only on the duration ratio, so its overshoot does not depend on the scale.
  BezierCorridorInput input = LShape(4.0, 5.0);
  {
    auto ipopt = MakeIpoptSolver();
    CorridorTrajectoryOptimizerOptions options;
    options.time_scaling_retry.max_tries = 20;
    const CorridorTrajectoryResult feasible =
        CorridorTrajectoryOptimizer(*ipopt, QpSettings{}, options).Optimize(input);
    ASSERT_EQ(feasible.status, Status::kSuccess) << feasible.message;
    input.durations = Eigen::Vector2d(feasible.durations[0], feasible.durations[1]) * 1.2;
  }
  const Eigen::Matrix2Xd junction_centres = [&] {
    Eigen::Matrix2Xd w(2, 3);
    w.col(0) = input.start;
    w.col(1) = 0.5 * (input.boxes[0].min.cwiseMax(input.boxes[1].min) +
                      input.boxes[0].max.cwiseMin(input.boxes[1].max));
    w.col(2) = input.goal;
    return w;
  }();
  MinSnapInput min_snap;
  min_snap.waypoints = junction_centres;
  min_snap.durations = input.durations;
  KktSolver kkt;
  const MinSnapSolution unconstrained = SolveMinSnap(min_snap, kkt);
  ASSERT_EQ(unconstrained.status, Status::kSuccess) << unconstrained.message;
  TrajectoryVerifier verifier;
  const TrajectoryVerificationInput check = VerificationFor(input);
  const TrajectoryVerificationReport min_snap_report = verifier.Verify(unconstrained.trajectory, check);
  ASSERT_EQ(min_snap_report.status, Status::kSuccess) << min_snap_report.message;
  EXPECT_GT(min_snap_report.sampled.corridor_distance_own_m, 0.01);
  EXPECT_GT(min_snap_report.sampled.corridor_distance_union_m, 0.01);
  EXPECT_GT(min_snap_report.exact.corridor_violation_m, 0.01);

  for (const char* backend : {"admm", "ipopt"}) {
    std::unique_ptr<QpSolver> solver =
        std::string(backend) == "admm" ? std::unique_ptr<QpSolver>(new AdmmSolver())
                                       : MakeIpoptSolver();
    CorridorTrajectoryOptimizer optimizer(*solver);
    const CorridorTrajectoryResult result = optimizer.Optimize(input);
    ASSERT_EQ(result.status, Status::kSuccess) << backend << ": " << result.message;
    const TrajectoryVerificationReport report = verifier.Verify(result.trajectory, check);
    std::string why;
    EXPECT_TRUE(PassesVerification(report, VerificationTolerances{}, &why)) << backend << ": " << why;
    EXPECT_LE(report.sampled.corridor_distance_own_m, 1e-5) << backend;
    // The corridor costs something: the constrained optimum is above the free one.
    EXPECT_GT(result.cost, unconstrained.cost) << backend;
  }
}

// ---------------------------------------------------------------- infeasibility and retry

TEST(CorridorTrajectoryOptimizer, ShortTimesAreInfeasibleAndTheRetryFixesThem) {
  // 3 m + 3.6 m at v_max = 0.5 m/s cannot be done in 2 + 2 s.
  const BezierCorridorInput input = LShape(2.0, 2.0);
  for (const char* backend : {"admm", "ipopt"}) {
    std::unique_ptr<QpSolver> solver =
        std::string(backend) == "admm" ? std::unique_ptr<QpSolver>(new AdmmSolver())
                                       : MakeIpoptSolver();
    CorridorTrajectoryOptimizerOptions options;
    CorridorTrajectoryOptimizer plain(*solver, QpSettings{}, options);
    const CorridorTrajectoryResult failed = plain.Optimize(input);
    EXPECT_EQ(failed.status, Status::kInfeasible) << backend << ": " << failed.message;
    EXPECT_EQ(failed.tries, 0);
    ASSERT_FALSE(failed.tightest.empty()) << backend;
    // The evidence names hodograph (velocity / acceleration) rows.
    bool names_a_limit = false;
    for (const TightConstraint& t : failed.tightest) {
      names_a_limit |= t.label.kind == RowLabel::Kind::kVelocity ||
                       t.label.kind == RowLabel::Kind::kAcceleration;
      EXPECT_FALSE(t.label.is_equality());
      EXPECT_EQ(t.description, DescribeRow(t.label));
    }
    EXPECT_TRUE(names_a_limit) << backend << ": " << failed.message;
    EXPECT_NE(failed.message.find("velocity"), std::string::npos) << failed.message;

    options.time_scaling_retry.factor = 1.5;
    options.time_scaling_retry.max_tries = 8;
    CorridorTrajectoryOptimizer retrying(*solver, QpSettings{}, options);
    const CorridorTrajectoryResult fixed = retrying.Optimize(input);
    ASSERT_EQ(fixed.status, Status::kSuccess) << backend << ": " << fixed.message;
    EXPECT_GT(fixed.tries, 0);
    EXPECT_NEAR(fixed.time_scale, std::pow(1.5, fixed.tries), 1e-12);
    ASSERT_EQ(fixed.durations.size(), 2u);
    EXPECT_NEAR(fixed.durations[0], 2.0 * fixed.time_scale, 1e-12);
    EXPECT_FALSE(fixed.infeasibility.empty());  // the first attempt's report is kept
    // The minimum total time at v_max is 13.2 s (two straight runs): the retry lands beyond.
    EXPECT_GT(fixed.durations[0] + fixed.durations[1], (3.0 + 3.6) / 0.5);
    TrajectoryVerifier verifier;
    std::string why;
    EXPECT_TRUE(PassesVerification(verifier.Verify(fixed.trajectory, VerificationFor(input)),
                                   VerificationTolerances{}, &why))
        << backend << ": " << why;
  }
}

// Scope `implicated`: only the segments whose rows carry the certificate are lengthened. A
// straight run of three boxes where only the last segment is too short (1.8 m in 1 s at
// v_max = 0.5 m/s): the first keeps its 20 s, and the trajectory ends up shorter than with
// every duration scaled.
TEST(CorridorTrajectoryOptimizer, ImplicatedScopeLengthensOnlyTheSegmentsTheEvidenceNames) {
  BezierCorridorInput input;
  input.boxes = {Box(0.0, 0.0, 2.2, 0.4), Box(1.8, 0.0, 4.2, 0.4), Box(3.8, 0.0, 6.0, 0.4)};
  input.durations = Eigen::Vector3d(20.0, 10.0, 1.0);
  input.start = Eigen::Vector2d(0.2, 0.2);
  input.goal = Eigen::Vector2d(5.8, 0.2);
  input.limits = Limits(0.5, 0.5);
  for (const char* backend : {"admm", "ipopt"}) {
    std::unique_ptr<QpSolver> solver =
        std::string(backend) == "admm" ? std::unique_ptr<QpSolver>(new AdmmSolver())
                                       : MakeIpoptSolver();
    CorridorTrajectoryOptimizerOptions options;
    options.time_scaling_retry.factor = 1.5;
    options.time_scaling_retry.max_tries = 10;
    const CorridorTrajectoryResult all =
        CorridorTrajectoryOptimizer(*solver, QpSettings{}, options).Optimize(input);
    ASSERT_EQ(all.status, Status::kSuccess) << backend << ": " << all.message;
    ASSERT_GT(all.tries, 0) << backend;
    EXPECT_EQ(all.lengthened_segments, 3) << backend;

    options.time_scaling_retry.scope = TimeScalingRetry::Scope::kImplicated;
    const CorridorTrajectoryResult implicated =
        CorridorTrajectoryOptimizer(*solver, QpSettings{}, options).Optimize(input);
    ASSERT_EQ(implicated.status, Status::kSuccess) << backend << ": " << implicated.message;
    ASSERT_GT(implicated.tries, 0) << backend;
    ASSERT_EQ(implicated.durations.size(), 3u);
    EXPECT_EQ(implicated.durations[0], 20.0) << backend;  // never named by the evidence
    EXPECT_LT(implicated.lengthened_segments, 3) << backend;
    // The last segment had to grow to at least its straight-run time at v_max.
    EXPECT_GE(implicated.durations[2], (5.8 - 4.2) / 0.5) << backend;
    const double total = implicated.durations[0] + implicated.durations[1] +
                         implicated.durations[2];
    EXPECT_LT(total, all.durations[0] + all.durations[1] + all.durations[2]) << backend;
    EXPECT_NEAR(implicated.time_scale, total / 31.0, 1e-12) << backend;
    TrajectoryVerifier verifier;
    std::string why;
    EXPECT_TRUE(PassesVerification(verifier.Verify(implicated.trajectory, VerificationFor(input)),
                                   VerificationTolerances{}, &why))
        << backend << ": " << why;
  }
}

// SLSQP cannot certify infeasibility: on the too-short L it stops at a point that violates
// the rows. The retry treats that like an infeasible solve (on_primal_failure), and without
// it the failure is final.
TEST(CorridorTrajectoryOptimizer, RetryAlsoFollowsAPrimalFailureWithoutCertificate) {
  const BezierCorridorInput input = LShape(2.0, 2.0);
  const std::unique_ptr<QpSolver> nlopt = MakeNloptSolver();
  CorridorTrajectoryOptimizerOptions options;
  options.time_scaling_retry.factor = 1.5;
  options.time_scaling_retry.max_tries = 8;
  options.time_scaling_retry.on_primal_failure = false;
  const CorridorTrajectoryResult stuck =
      CorridorTrajectoryOptimizer(*nlopt, QpSettings{}, options).Optimize(input);
  ASSERT_NE(stuck.status, Status::kSuccess) << stuck.message;
  ASSERT_NE(stuck.status, Status::kInfeasible) << "nlopt now certifies infeasibility; this "
                                                  "test needs another uncertified backend";
  EXPECT_EQ(stuck.tries, 0);
  // The point it stopped at really violates the rows (independent check on the QP).
  QpProblem problem;
  std::string message;
  BezierCorridorInput first = input;
  first.options = options.formulation;
  ASSERT_EQ(BezierCorridorFormulation().Build(first, &problem, &message), Status::kSuccess);
  EXPECT_FALSE(ResidualsWithinTolerance(problem, stuck.qp.x,
                                        Eigen::VectorXd::Zero(problem.num_constraints()),
                                        QpSettings{}, false));

  options.time_scaling_retry.on_primal_failure = true;
  const CorridorTrajectoryResult fixed =
      CorridorTrajectoryOptimizer(*nlopt, QpSettings{}, options).Optimize(input);
  ASSERT_EQ(fixed.status, Status::kSuccess) << fixed.message;
  EXPECT_GT(fixed.tries, 0);
  EXPECT_NE(fixed.message.find("without certificate"), std::string::npos) << fixed.message;
  EXPECT_GT(fixed.durations[0] + fixed.durations[1], (3.0 + 3.6) / 0.5);
  TrajectoryVerifier verifier;
  std::string why;
  EXPECT_TRUE(PassesVerification(verifier.Verify(fixed.trajectory, VerificationFor(input)),
                                 VerificationTolerances{}, &why))
      << why;
}

TEST(BezierCorridorFormulation, GeometricImpossibilitiesAreReportedBeforeSolving) {
  BezierCorridorFormulation formulation;
  QpProblem problem;
  std::string message;
  BezierCorridorInput outside = LShape(5.0, 5.0);
  outside.start = Eigen::Vector2d(-0.1, 0.2);
  EXPECT_EQ(formulation.Build(outside, &problem, &message), Status::kInfeasible);
  EXPECT_NE(message.find("start"), std::string::npos) << message;

  BezierCorridorInput thin = LShape(5.0, 5.0);
  thin.options.margin = 0.25;  // the strips are 0.4 m wide
  EXPECT_EQ(formulation.Build(thin, &problem, &message), Status::kInfeasible);
  EXPECT_NE(message.find("margin"), std::string::npos) << message;

  BezierCorridorInput apart = LShape(5.0, 5.0);
  apart.boxes[1] = Box(3.3, 0.0, 3.6, 4.0);
  apart.goal = Eigen::Vector2d(3.5, 3.8);
  EXPECT_EQ(formulation.Build(apart, &problem, &message), Status::kInfeasible);
  EXPECT_NE(message.find("do not intersect"), std::string::npos) << message;

  BezierCorridorInput fast = LShape(5.0, 5.0);
  fast.start_derivatives = Eigen::MatrixXd::Zero(2, 3);
  fast.start_derivatives(1, 0) = 0.7;  // v_max = 0.5
  EXPECT_EQ(formulation.Build(fast, &problem, &message), Status::kInfeasible);
  EXPECT_NE(message.find("beyond the limit"), std::string::npos) << message;

  BezierCorridorInput bad = LShape(5.0, -1.0);
  EXPECT_EQ(formulation.Build(bad, &problem, &message), Status::kInvalidInput);
  bad = LShape(5.0, 5.0);
  bad.options.degree = 6;  // < 2k − 1 = 7
  EXPECT_EQ(formulation.Build(bad, &problem, &message), Status::kInvalidInput);
  bad = LShape(5.0, 5.0);
  bad.limits.v_max = 0.0;
  EXPECT_EQ(formulation.Build(bad, &problem, &message), Status::kInvalidInput);
}

// ---------------------------------------------------------------- verification

// p(t) = (t, t) on [0, 1]: per-axis speed 1, Euclidean √2, no acceleration; box
// [0, 0.5] × [0, 1] leaves the end point (1, 1) 0.5 m outside.
TEST(TrajectoryVerifier, ClosedFormLineAgainstBoxAndLimits) {
  Eigen::MatrixXd coefficients(2, 2);
  coefficients << 0.0, 1.0, 0.0, 1.0;
  const PolynomialTrajectory line({1.0}, {coefficients});
  TrajectoryVerificationInput check;
  check.limits = Limits(1.0, 1.0);
  check.boxes = {Box(0.0, 0.0, 0.5, 1.0)};
  check.start_state = Eigen::MatrixXd::Zero(2, 2);
  check.start_state.col(1) = Eigen::Vector2d(1.0, 0.5);  // true start velocity (1, 1)
  TrajectoryVerificationOptions options;
  options.sample_spacing_s = 1e-3;
  const TrajectoryVerificationReport report = TrajectoryVerifier(options).Verify(line, check);
  ASSERT_EQ(report.status, Status::kSuccess) << report.message;
  EXPECT_EQ(report.sampled.samples, 1001);
  EXPECT_NEAR(report.sampled.velocity.axis_ratio(), 1.0, 1e-12);
  EXPECT_NEAR(report.sampled.velocity.norm_ratio(), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(report.exact.velocity.max_norm, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(report.sampled.acceleration.max_axis, 0.0, 1e-12);
  EXPECT_NEAR(report.exact.corridor_violation_m, 0.5, 1e-12);
  EXPECT_NEAR(report.sampled.corridor_distance_own_m, 0.5, 1e-12);
  EXPECT_NEAR(report.start_error[0], 0.0, 1e-15);
  EXPECT_NEAR(report.start_error[1], 0.5, 1e-12);
  std::string why;
  EXPECT_FALSE(PassesVerification(report, VerificationTolerances{}, &why));
  EXPECT_NE(why.find("outside its box"), std::string::npos) << why;
}

// Two segments with a position jump of 0.1 (y) and a velocity jump of 1 (x) at t = 1; the
// first segment leaves its own box but stays in the second one (union distance 0); the line
// y = 0 runs 0.5 m below a wall of cells at y ≥ 0.5 (clearance 0.5 within the field's bound).
TEST(TrajectoryVerifier, JumpsUnionDistanceAndClearance) {
  Eigen::MatrixXd first(2, 2);
  first << 0.0, 1.0, 0.0, 0.0;  // (t, 0) on [0, 1]
  Eigen::MatrixXd second(2, 2);
  second << 1.0, 2.0, 0.1, 0.0;  // (1 + 2s, 0.1) on s ∈ [0, 1]
  const PolynomialTrajectory trajectory({1.0, 1.0}, {first, second});
  GridMap map(80, 40, 0.05, Eigen::Vector2d(-1.0, -1.0));
  for (int x = 0; x < 80; ++x) {
    for (int y = 30; y < 40; ++y) map.Set({x, y}, Occupancy::kOccupied);  // y ≥ 0.5 m
  }
  DistanceFieldOptions field_options;
  field_options.outside_is_blocked = false;
  const DistanceField field(map, field_options);
  TrajectoryVerificationInput check;
  check.limits = Limits(2.0, 1.0);
  check.boxes = {Box(0.0, -0.1, 0.6, 0.1), Box(0.5, -0.1, 3.0, 0.2)};
  check.field = &field;
  TrajectoryVerificationOptions options;
  options.continuity_order = 1;
  const TrajectoryVerificationReport report = TrajectoryVerifier(options).Verify(trajectory, check);
  ASSERT_EQ(report.status, Status::kSuccess) << report.message;
  ASSERT_EQ(report.max_jump.size(), 2);
  EXPECT_NEAR(report.max_jump[0], 0.1, 1e-12);
  EXPECT_NEAR(report.max_jump[1], 1.0, 1e-12);
  // The joint sample t = 1 belongs to segment 2, so segment 1's farthest sample is t = 0.999.
  EXPECT_NEAR(report.sampled.corridor_distance_own_m, 0.399, 1e-12);
  EXPECT_NEAR(report.sampled.corridor_distance_union_m, 0.0, 1e-15);
  EXPECT_NEAR(report.exact.corridor_violation_m, 0.4, 1e-12);
  EXPECT_NEAR(report.sampled.velocity.max_axis, 2.0, 1e-12);
  EXPECT_NEAR(report.sampled.velocity.axis_ratio(), 1.0, 1e-12);
  const double bound = (std::sqrt(2.0) - 1.0) / 2.0 * 0.05 + 0.05 / std::sqrt(2.0);
  EXPECT_NEAR(report.sampled.min_clearance_m, 0.4, bound);  // y = 0.1 on segment 2
  EXPECT_GE(report.sampled.min_clearance_time_s, 1.0);
}

// The sampled checks evaluate a sample only where some extremum can change (Lipschitz bounds
// from the hodographs' hulls, times the spacing). Checked against brute force over every
// sample time on random curves over a generated home, with boxes that the curves leave and a
// map they leave too: the same maxima of |v|, ‖v‖, |a|, ‖a‖ (and the time of the per-axis
// ones), corridor distances and minimum clearance (time and point). Also the Lipschitz
// constant of Clearance itself on random point pairs.
TEST(TrajectoryVerifier, SkippedSamplesLeaveEveryExtremumExact) {
  HomeGeneratorOptions home_options;
  home_options.obstacle_count = 24;
  const HomeGeneratorResult home = GenerateHome(home_options);
  ASSERT_EQ(home.status, Status::kSuccess) << home.message;
  const DistanceField field(home.home.map);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> coordinate(-1.0, 11.0);  // the map is 10 m × 10 m
  for (int pair = 0; pair < 20000; ++pair) {
    const Eigen::Vector2d a(coordinate(rng), coordinate(rng));
    const Eigen::Vector2d b = a + 0.03 * Eigen::Vector2d(coordinate(rng), coordinate(rng));
    ASSERT_LE(std::abs(field.Clearance(a) - field.Clearance(b)), 2.5 * (a - b).norm() + 1e-12)
        << a.transpose() << " / " << b.transpose();
  }
  TrajectoryVerifier verifier;
  int skipped_somewhere = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> durations;
    std::vector<Eigen::MatrixXd> segments;
    std::vector<AxisAlignedBox> boxes;
    Eigen::Vector2d from(coordinate(rng), coordinate(rng));
    for (int j = 0; j < 3; ++j) {
      Eigen::MatrixXd points(2, 6);
      points.col(0) = from;
      for (int i = 1; i < 6; ++i) {
        points.col(i) = from + 0.4 * Eigen::Vector2d(coordinate(rng), coordinate(rng));
      }
      from = points.col(5);
      durations.push_back(5.0 + 10.0 * (j + trial % 3));
      segments.push_back(BezierSegment(points, durations.back()).MonomialCoefficients());
      // The control points' bounding box, shrunk: the curve is mostly inside, partly not.
      const Eigen::Vector2d lo = points.rowwise().minCoeff(), hi = points.rowwise().maxCoeff();
      const Eigen::Vector2d middle = 0.5 * (lo + hi), half = 0.35 * (hi - lo);
      boxes.push_back(AxisAlignedBox{middle - half, middle + half});
    }
    const PolynomialTrajectory trajectory(durations, segments);
    TrajectoryVerificationInput check;
    check.field = &field;
    check.boxes = boxes;
    const TrajectoryVerificationReport report = verifier.Verify(trajectory, check);
    ASSERT_EQ(report.status, Status::kSuccess) << report.message;
    const SampledChecks& sampled = report.sampled;
    double v_axis = -1, v_norm = 0, a_axis = -1, a_norm = 0, own = 0, united = 0;
    double v_axis_time = 0, a_axis_time = 0, best = INFINITY, best_time = 0;
    Eigen::VectorXd best_point;
    const double total = trajectory.total_duration();
    for (int k = 0; k < sampled.samples; ++k) {
      const double t = std::min(k * sampled.spacing_s, total);
      int j = 0;  // a joint sample belongs to the later segment
      while (j + 1 < 3 && t >= trajectory.start_time(j + 1)) ++j;
      const Eigen::VectorXd p = trajectory.Evaluate(t, 0);
      const Eigen::VectorXd v = trajectory.Evaluate(t, 1);
      const Eigen::VectorXd acc = trajectory.Evaluate(t, 2);
      if (v.cwiseAbs().maxCoeff() > v_axis) v_axis = v.cwiseAbs().maxCoeff(), v_axis_time = t;
      if (acc.cwiseAbs().maxCoeff() > a_axis) a_axis = acc.cwiseAbs().maxCoeff(), a_axis_time = t;
      v_norm = std::max(v_norm, v.norm());
      a_norm = std::max(a_norm, acc.norm());
      auto outside = [&](const AxisAlignedBox& box) {
        return (p - p.cwiseMax(box.min).cwiseMin(box.max)).norm();
      };
      own = std::max(own, outside(boxes[j]));
      united = std::max(united, std::min({outside(boxes[0]), outside(boxes[1]), outside(boxes[2])}));
      const double c = field.Clearance(Eigen::Vector2d(p[0], p[1]));
      if (c < best) best = c, best_time = t, best_point = p;
    }
    const double tol = 1e-9;
    EXPECT_NEAR(sampled.velocity.max_axis, v_axis, tol * v_axis) << "trial " << trial;
    EXPECT_NEAR(sampled.velocity.max_norm, v_norm, tol * v_norm) << "trial " << trial;
    EXPECT_NEAR(sampled.acceleration.max_axis, a_axis, tol * a_axis) << "trial " << trial;
    EXPECT_NEAR(sampled.acceleration.max_norm, a_norm, tol * a_norm) << "trial " << trial;
    EXPECT_NEAR(sampled.velocity.time_s, v_axis_time, 1.5 * sampled.spacing_s) << "trial " << trial;
    EXPECT_NEAR(sampled.acceleration.time_s, a_axis_time, 1.5 * sampled.spacing_s)
        << "trial " << trial;
    EXPECT_NEAR(sampled.corridor_distance_own_m, own, 1e-12) << "trial " << trial;
    EXPECT_NEAR(sampled.corridor_distance_union_m, united, 1e-12) << "trial " << trial;
    EXPECT_NEAR(sampled.min_clearance_m, best, 1e-12) << "trial " << trial;
    EXPECT_NEAR(sampled.min_clearance_time_s, best_time, 1.5 * sampled.spacing_s);
    EXPECT_LE((sampled.min_clearance_point - best_point).cwiseAbs().maxCoeff(), 1e-3);
    skipped_somewhere += sampled.evaluated_samples < sampled.samples / 2;
  }
  EXPECT_GT(skipped_somewhere, 5);
}

// Brute force over every sample time: the largest distance outside the union of `boxes` and
// the smallest clearance.
void BruteForceCorridorAndClearance(const PolynomialTrajectory& trajectory, double spacing,
                                    int samples, const std::vector<AxisAlignedBox>& boxes,
                                    const DistanceField* field, double* united, double* best) {
  *united = 0.0;
  *best = INFINITY;
  for (int k = 0; k < samples; ++k) {
    const double t = std::min(k * spacing, trajectory.total_duration());
    const Eigen::VectorXd p = trajectory.Evaluate(t, 0);
    double nearest = INFINITY;
    for (const AxisAlignedBox& box : boxes) {
      nearest = std::min(nearest, (p - p.cwiseMax(box.min).cwiseMin(box.max)).norm());
    }
    if (!boxes.empty()) *united = std::max(*united, nearest);
    if (field) *best = std::min(*best, field->Clearance(Eigen::Vector2d(p[0], p[1])));
  }
}

// Two cases the random curves above do not reach (both found in review): a curve that leaves
// its own box deep into the next one and later bulges a little outside the union (the union's
// running maximum, not the own box's, bounds what a skipped sample may hide), and a curve that
// crosses the map's edge by 1 mm (Clearance falls continuously to 0 at the edge when the
// exterior is blocked; without that, every sample near the edge is evaluated).
TEST(TrajectoryVerifier, SkippedSamplesHonourOverlappingBoxesAndTheMapEdge) {
  TrajectoryVerifier verifier;
  {
    const std::vector<AxisAlignedBox> boxes = {Box(0, 0, 1, 1), Box(1, 0, 3, 1)};
    Eigen::MatrixXd line(2, 2), bump(2, 3);
    line << 0.5, 2.0, 0.5, 0.9;        // (0.5, 0.5) -> (2, 0.9) in 1 s: leaves box 0 by 1 m
    bump << 2.0, 2.0, 2.0, 0.9, 1.2, 0.9;  // up to y = 1.05 in 10 s: 5 cm outside both boxes
    const PolynomialTrajectory trajectory(
        {1.0, 10.0}, {BezierSegment(line, 1.0).MonomialCoefficients(),
                      BezierSegment(bump, 10.0).MonomialCoefficients()});
    TrajectoryVerificationInput check;
    check.boxes = boxes;
    const TrajectoryVerificationReport report = verifier.Verify(trajectory, check);
    ASSERT_EQ(report.status, Status::kSuccess) << report.message;
    double united = 0.0, unused = 0.0;
    BruteForceCorridorAndClearance(trajectory, report.sampled.spacing_s, report.sampled.samples,
                                   boxes, nullptr, &united, &unused);
    EXPECT_NEAR(united, 0.05, 1e-6);
    EXPECT_NEAR(report.sampled.corridor_distance_union_m, united, 1e-12);
    EXPECT_LT(report.sampled.evaluated_samples, report.sampled.samples);  // it still skips
  }
  GridMap map(40, 40, 0.05, Eigen::Vector2d(0.0, 0.0));
  map.Set(Cell{20, 20}, Occupancy::kOccupied);
  for (const bool blocked_outside : {true, false}) {
    DistanceFieldOptions options;
    options.outside_is_blocked = blocked_outside;
    const DistanceField field(map, options);
    if (blocked_outside) {  // continuous across the edge: both sides ~0
      EXPECT_NEAR(field.Clearance(Eigen::Vector2d(1e-9, 1.0)), 0.0, 1e-8);
      EXPECT_NEAR(field.Clearance(Eigen::Vector2d(-1e-9, 1.0)), 0.0, 1e-8);
    }
    Eigen::MatrixXd fast(2, 2), past_edge(2, 3);
    fast << 1.0525, 1.5, 1.025, 1.025;             // a fast start by the blocked cell
    past_edge << 0.001, -0.003, 0.001, 1.0, 1.0, 1.0;  // 1 mm beyond the left edge at t = 0.6
    const PolynomialTrajectory trajectory(
        {0.1, 1.0}, {BezierSegment(fast, 0.1).MonomialCoefficients(),
                     BezierSegment(past_edge, 1.0).MonomialCoefficients()});
    TrajectoryVerificationInput check;
    check.field = &field;
    const TrajectoryVerificationReport report = verifier.Verify(trajectory, check);
    ASSERT_EQ(report.status, Status::kSuccess) << report.message;
    double unused = 0.0, best = 0.0;
    BruteForceCorridorAndClearance(trajectory, report.sampled.spacing_s, report.sampled.samples,
                                   {}, &field, &unused, &best);
    EXPECT_NEAR(best, -0.001, 1e-9) << "outside_is_blocked " << blocked_outside;
    EXPECT_NEAR(report.sampled.min_clearance_m, best, 1e-12)
        << "outside_is_blocked " << blocked_outside;
  }
}

TEST(TrajectoryVerifier, RejectsMismatchedInput) {
  Eigen::MatrixXd line(2, 2);
  line << 0.0, 1.0, 0.0, 1.0;
  const PolynomialTrajectory trajectory({1.0}, {line});
  TrajectoryVerificationInput check;
  check.boxes = {Box(0, 0, 1, 1), Box(0, 0, 1, 1)};
  EXPECT_EQ(TrajectoryVerifier().Verify(trajectory, check).status, Status::kInvalidInput);
  TrajectoryVerificationOptions bad;
  bad.sample_spacing_s = 0.0;
  EXPECT_EQ(TrajectoryVerifier(bad).Verify(trajectory, {}).status, Status::kInvalidInput);
}

// ---------------------------------------------------------------- pipelines

struct Pipeline {
  Corridor corridor;
  std::vector<double> durations;
  Eigen::Vector2d start;
  Eigen::Vector2d goal;
};

// Inflate by the robot radius, A*, box_inflation, trapezoidal allocation on the junction
// centres.
Pipeline Plan(const GridMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
              double radius, const KinematicLimits& limits) {
  Pipeline plan;
  plan.start = start;
  plan.goal = goal;
  const GridMap inflated = InflateObstacles(map, radius);
  AStarSearch astar;
  const SearchResult path = astar.Search(inflated, map.WorldToCell(start), map.WorldToCell(goal));
  EXPECT_EQ(path.status, Status::kSuccess) << path.message;
  if (path.status != Status::kSuccess) return plan;
  const CorridorResult corridor = BoxInflationCorridor().Generate(inflated, path.cells);
  EXPECT_EQ(corridor.status, Status::kSuccess) << corridor.message;
  if (corridor.status != Status::kSuccess) return plan;
  plan.corridor = corridor.corridor;
  EXPECT_EQ(plan.corridor.Verify(inflated, start, goal), "");
  const AllocationResult allocation = TimeAllocatorRegistry().Create("trapezoidal")->Allocate(
      plan.corridor.Waypoints(start, goal), limits);
  EXPECT_EQ(allocation.status, Status::kSuccess) << allocation.message;
  plan.durations = allocation.durations;
  return plan;
}

// What one case of the matrix gave (printed as the test's record).
struct CaseOutcome {
  int boxes = 0;
  double duration_spread = 0.0;  // T_max / T_min
  int tries = 0;
  double ipopt_cost = 0.0;
  double ipopt_eliminated_cost = 0.0;
  double ipm_cost = 0.0;
  Status admm_status = Status::kSolverError;
  double admm_cost = 0.0;
};

// The acceptance checks on one produced trajectory (sampled clearance on the
// ORIGINAL map).
void ExpectAccepted(const CorridorTrajectoryResult& result, const Pipeline& plan,
                    const KinematicLimits& limits, const DistanceField& field,
                    const std::string& what) {
  const BezierCorridorInput input = MakeBezierCorridorInput(plan.corridor, plan.start, plan.goal,
                                                            result.durations, limits);
  const TrajectoryVerificationReport report =
      TrajectoryVerifier().Verify(result.trajectory, VerificationFor(input, &field));
  std::string why;
  EXPECT_TRUE(PassesVerification(report, VerificationTolerances{}, &why)) << what << ": " << why;
  EXPECT_LE(report.sampled.spacing_s, 1e-3) << what;
  EXPECT_GE(report.sampled.min_clearance_m, 0.0) << what;
  EXPECT_LE(report.sampled.corridor_distance_own_m, 1e-5) << what;
}

// The durations: trapezoidal, lengthened by ipopt's time-scaling retry until the QP is
// feasible. Then the SAME QP (no more retries) with ipopt in both forms and with admm:
//  - ipopt on the eliminated form (eqs. 9–10 exact by construction, the form to use with
//    Ipopt): every acceptance check (corridor ≤ 1e-5 m, limits ≤ 1e-4 relative, clearance
//    ≥ 0, jumps and boundary ≤ 1e-6); ipopt on the rows form gives the durations and the
//    same objective to 1e-4 relative (a second formulation of the same optimum; Ipopt's
//    default tolerance leaves ~1e-5 in the objective, and on the rows form up to ~2e-6 in
//    jerk jumps, seen on home 49/2). Ipopt may end `approximate` (its own dual criterion
//    met, trajlab's re-check not) with a point primal feasible to 1e-6: the trajectory
//    checks then decide;
//  - admm (polishing on, eps 1e-8, max_iter 50 000 = configs/paper.yaml's qp.max_iter):
//    whenever it reports success, every acceptance check and ipopt's objective to 1e-3;
//    otherwise only iteration_limit is an acceptable answer, and it is REQUIRED to succeed
//    when T_max/T_min ≤ 8. Why the rule: the snap cost of segment j scales as T_j^(−7), so
//    the QP's curvature spans ≥ (T_max/T_min)^7 and ADMM's iteration count grows with it;
//    narrow diagonal gaps between furniture give chains of 1–3-cell boxes and 0.2 s
//    segments next to 9–13 s ones (spread 45–66), where admm needs 12 000–50 000+
//    iterations (docs/bezier_corridor.md has the table).
CaseOutcome SolveAndCheck(const Pipeline& plan, const GridMap& map, const KinematicLimits& limits,
                          const std::string& name) {
  CaseOutcome outcome;
  EXPECT_FALSE(plan.durations.empty()) << name;
  if (plan.durations.empty()) return outcome;
  outcome.boxes = plan.corridor.size();
  outcome.duration_spread = *std::max_element(plan.durations.begin(), plan.durations.end()) /
                            *std::min_element(plan.durations.begin(), plan.durations.end());
  const DistanceField field(map);  // the ORIGINAL map
  std::unique_ptr<QpSolver> ipopt = MakeIpoptSolver();
  CorridorTrajectoryOptimizerOptions retrying;
  retrying.time_scaling_retry.max_tries = 6;
  auto ipopt_answered = [](const CorridorTrajectoryResult& r) {
    return r.status == Status::kSuccess ||
           (r.status == Status::kApproximate && r.qp.residuals.primal <= 1e-6);
  };
  const CorridorTrajectoryResult ipopt_rows =
      CorridorTrajectoryOptimizer(*ipopt, QpSettings{}, retrying)
          .Optimize(plan.corridor, plan.start, plan.goal, plan.durations, limits);
  EXPECT_TRUE(ipopt_answered(ipopt_rows)) << name << " ipopt: " << ipopt_rows.message;
  if (!ipopt_answered(ipopt_rows)) return outcome;
  outcome.tries = ipopt_rows.tries;
  outcome.ipopt_cost = ipopt_rows.cost;
  const std::vector<double>& durations = ipopt_rows.durations;

  CorridorTrajectoryOptimizerOptions eliminated;
  eliminated.formulation.eliminate_equalities = true;
  const CorridorTrajectoryResult ipopt_eliminated =
      CorridorTrajectoryOptimizer(*ipopt, QpSettings{}, eliminated)
          .Optimize(plan.corridor, plan.start, plan.goal, durations, limits);
  EXPECT_TRUE(ipopt_answered(ipopt_eliminated))
      << name << " ipopt eliminated: " << ipopt_eliminated.message;
  if (ipopt_answered(ipopt_eliminated)) {
    outcome.ipopt_eliminated_cost = ipopt_eliminated.cost;
    ExpectAccepted(ipopt_eliminated, plan, limits, field, name + " ipopt eliminated");
    EXPECT_NEAR(ipopt_eliminated.cost, ipopt_rows.cost, 1e-4 * ipopt_rows.cost) << name;
  }

  // ipm (trajlab's interior point) on the same QP: it must solve every case, and to the
  // same optimum.
  const IpmSolver ipm;
  const CorridorTrajectoryResult ipm_result =
      CorridorTrajectoryOptimizer(ipm, QpSettings{}, CorridorTrajectoryOptimizerOptions{})
          .Optimize(plan.corridor, plan.start, plan.goal, durations, limits);
  EXPECT_EQ(ipm_result.status, Status::kSuccess) << name << " ipm: " << ipm_result.message;
  outcome.ipm_cost = ipm_result.cost;
  if (ipm_result.status == Status::kSuccess) {
    ExpectAccepted(ipm_result, plan, limits, field, name + " ipm");
    EXPECT_NEAR(ipm_result.cost, ipopt_rows.cost, 1e-3 * ipopt_rows.cost) << name;
  }

  AdmmOptions admm_options;
  admm_options.polish = true;
  const AdmmSolver admm(admm_options);
  QpSettings admm_settings;
  admm_settings.eps_abs = admm_settings.eps_rel = 1e-8;
  // The project's own admm budget (configs/paper.yaml, qp.max_iter): with exact footprint
  // inflation the corridors are narrower and two well-conditioned cases (spread <= 8) need
  // more than the default 10 000 iterations.
  admm_settings.max_iter = 50000;
  const CorridorTrajectoryResult admm_result =
      CorridorTrajectoryOptimizer(admm, admm_settings, CorridorTrajectoryOptimizerOptions{})
          .Optimize(plan.corridor, plan.start, plan.goal, durations, limits);
  outcome.admm_status = admm_result.status;
  outcome.admm_cost = admm_result.cost;
  if (admm_result.status == Status::kSuccess) {
    ExpectAccepted(admm_result, plan, limits, field, name + " admm");
    EXPECT_NEAR(admm_result.cost, ipopt_rows.cost, 1e-3 * ipopt_rows.cost) << name;
  } else {
    EXPECT_EQ(admm_result.status, Status::kIterationLimit) << name << ": " << admm_result.message;
    EXPECT_GT(outcome.duration_spread, 8.0)
        << name << ": admm failed on a well-conditioned QP: " << admm_result.message;
  }
  return outcome;
}

void Record(const std::string& name, const CaseOutcome& o) {
  std::ostringstream os;
  os.precision(9);
  os << name << ": boxes " << o.boxes << ", T spread " << o.duration_spread << ", retries "
     << o.tries << ", ipopt " << o.ipopt_cost << ", ipopt eliminated " << o.ipopt_eliminated_cost
     << ", ipm " << o.ipm_cost << ", admm " << ToString(o.admm_status) << " " << o.admm_cost;
  ::testing::Test::RecordProperty(name, os.str());
  std::cout << "[ case     ] " << os.str() << "\n";
}

// Seeds 1..5 of both home sizes, all of them (see SolveAndCheck for what is asserted).
TEST(BezierCorridorPipeline, GeneratedHomes) {
  const KinematicLimits limits = Limits(0.25, 0.25);
  for (int count : {24, 49}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      HomeGeneratorOptions options;
      options.obstacle_count = count;
      options.seed = seed;
      const HomeGeneratorResult home = GenerateHome(options);
      ASSERT_EQ(home.status, Status::kSuccess) << home.message;
      const StartGoalResult query = PickStartGoalAcrossHome(home.home);
      ASSERT_EQ(query.status, Status::kSuccess) << query.message;
      const Pipeline plan = Plan(home.home.map, query.start, query.goal, 0.2, limits);
      const std::string name = "home " + std::to_string(count) + "/" + std::to_string(seed);
      Record(name, SolveAndCheck(plan, home.home.map, limits, name));
    }
  }
}

// The free cell with clearance ≥ `clearance` nearest to `target` (brute force).
Eigen::Vector2d FreePointNear(const GridMap& map, const DistanceField& field,
                              const Eigen::Vector2d& target, double clearance) {
  Eigen::Vector2d best = target;
  double best_distance = INFINITY;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.IsFree(x, y) || field.DistanceToBlocked({x, y}) < clearance) continue;
      const Eigen::Vector2d c = map.CellCenter({x, y});
      const double d = (c - target).norm();
      if (d < best_distance) {
        best_distance = d;
        best = c;
      }
    }
  }
  return best;
}

TEST(BezierCorridorPipeline, Turtlebot3World) {
  const ReadResult<GridMap> loaded =
      LoadMap(std::string(TRAJLAB_TEST_DATA_DIR) + "/rosmaps/turtlebot3_world/map.yaml");
  ASSERT_TRUE(loaded.ok()) << loaded.message;
  const GridMap& map = loaded.value;
  const DistanceField field(map);
  const double radius = 0.15;
  const Eigen::Vector2d start = FreePointNear(map, field, {-1.6, -0.6}, radius + 0.1);
  const Eigen::Vector2d goal = FreePointNear(map, field, {1.6, 0.6}, radius + 0.1);
  const KinematicLimits limits = Limits(0.25, 0.25);
  const Pipeline plan = Plan(map, start, goal, radius, limits);
  Record("turtlebot3_world", SolveAndCheck(plan, map, limits, "turtlebot3_world"));
}

// ---------------------------------------------------------------- CLI

// Writes `map` as a ROS map (P5 PGM: 254 free, 0 occupied, top row first) at `base`.yaml.
std::string WriteRosMap(const GridMap& map, const std::string& base) {
  const std::string pgm_path = base + ".pgm";
  std::ofstream pgm(pgm_path, std::ios::binary);
  pgm << "P5\n" << map.width() << " " << map.height() << "\n255\n";
  for (int y = map.height() - 1; y >= 0; --y) {
    for (int x = 0; x < map.width(); ++x) pgm.put(static_cast<char>(map.IsFree(x, y) ? 254 : 0));
  }
  std::ofstream yaml(base + ".yaml");
  yaml << "image: " << pgm_path << "\nresolution: " << map.resolution() << "\norigin: ["
       << map.origin().x() << ", " << map.origin().y() << ", 0.0]\n"
       << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return base + ".yaml";
}

TEST(CorridorCommand, PrintsBoxesAndReportsErrors) {
  HomeGeneratorOptions options;
  options.obstacle_count = 24;
  const HomeGeneratorResult home = GenerateHome(options);
  ASSERT_EQ(home.status, Status::kSuccess);
  const std::string base =
      ::testing::TempDir() + "/bezier_corridor_cli_" + std::to_string(::getpid());
  const std::string map_path = WriteRosMap(home.home.map, base);
  const StartGoalResult query = PickStartGoalAcrossHome(home.home);
  ASSERT_EQ(query.status, Status::kSuccess);
  auto point = [](const Eigen::Vector2d& p) {
    std::ostringstream os;
    os.precision(17);
    os << p.x() << "," << p.y();
    return os.str();
  };
  CorridorArgs args;
  args.map = map_path;
  args.start = point(query.start);
  args.goal = point(query.goal);
  args.json_path = base + ".json";
  std::ostringstream out, err;
  ASSERT_EQ(RunCorridorCommand(args, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("box 0"), std::string::npos) << out.str();
  std::ifstream json_file(args.json_path);
  const nlohmann::json json = nlohmann::json::parse(json_file);
  ASSERT_TRUE(json.contains("boxes"));
  // The boxes are those of box_inflation on the inflated map (recomputed here).
  const GridMap inflated = InflateObstacles(home.home.map, args.radius);
  AStarSearch astar;
  const SearchResult path = astar.Search(inflated, query.start_cell, query.goal_cell);
  const CorridorResult corridor = BoxInflationCorridor().Generate(inflated, path.cells);
  ASSERT_EQ(json["boxes"].size(), corridor.corridor.boxes.size());
  for (std::size_t j = 0; j < corridor.corridor.boxes.size(); ++j) {
    EXPECT_NEAR(json["boxes"][j]["min"][0].get<double>(), corridor.corridor.boxes[j].min().x(), 1e-9);
    EXPECT_NEAR(json["boxes"][j]["max"][1].get<double>(), corridor.corridor.boxes[j].max().y(), 1e-9);
  }

  CorridorArgs blocked = args;
  blocked.json_path.clear();
  blocked.start = "0.02,0.02";  // inside the outer wall
  std::ostringstream out2, err2;
  EXPECT_EQ(RunCorridorCommand(blocked, out2, err2), 2);
  EXPECT_NE(err2.str().find("start"), std::string::npos) << err2.str();

  CorridorArgs malformed = blocked;
  malformed.start = "1;2";
  std::ostringstream out3, err3;
  EXPECT_EQ(RunCorridorCommand(malformed, out3, err3), 2);

  CorridorArgs missing = args;
  missing.map = base + "_missing.yaml";
  std::ostringstream out4, err4;
  EXPECT_EQ(RunCorridorCommand(missing, out4, err4), 2);

  // Two rooms separated by a full wall: both points free, no path.
  GridMap split(40, 20, 0.05, Eigen::Vector2d::Zero());
  for (int y = 0; y < 20; ++y) split.Set({20, y}, Occupancy::kOccupied);
  CorridorArgs unreachable;
  unreachable.map = WriteRosMap(split, base + "_split");
  unreachable.start = "0.5,0.5";
  unreachable.goal = "1.5,0.5";
  unreachable.radius = 0.1;
  std::ostringstream out5, err5;
  EXPECT_EQ(RunCorridorCommand(unreachable, out5, err5), 1) << err5.str();
  EXPECT_FALSE(err5.str().empty());
  for (const char* suffix : {".yaml", ".pgm", ".json", "_split.yaml", "_split.pgm"}) {
    std::remove((base + suffix).c_str());
  }
}

}  // namespace
}  // namespace trajlab
