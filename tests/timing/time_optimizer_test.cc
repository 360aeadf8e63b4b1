// Time optimisers (solvers/timing/) against independent truth: a brute-force scan of the
// global factor, single-segment perturbations of the answer, and the closed-form duration of a
// one-box rest-to-rest move whose control points are all fixed by the boundary rows.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/formulation/bezier_corridor_formulation.h"
#include "solvers/qp/qp_registry.h"
#include "solvers/timing/limit_slack.h"
#include "solvers/timing/time_optimizers.h"
#include "timealloc/time_allocator_registry.h"

namespace trajlab {
namespace {

struct Case {
  Corridor corridor;
  FormulationInput input;
  std::vector<double> allocated;
};

// A corridor of world boxes from `start` to `goal`, with the trapezoidal allocation of its
// junction points at v_max = a_max = 0.25.
Case MakeCase(const std::vector<Eigen::AlignedBox2d>& boxes, Eigen::Vector2d start,
              Eigen::Vector2d goal) {
  Case c;
  c.corridor.boxes = boxes;
  c.input.start = start;
  c.input.goal = goal;
  c.input.waypoints = Eigen::Matrix2Xd(2, 2);
  c.input.waypoints << start, goal;
  c.input.limits.v_max = 0.25;
  c.input.limits.a_max = 0.25;
  const AllocationResult a = TimeAllocatorRegistry().Create("trapezoidal")->Allocate(
      c.corridor.Waypoints(start, goal), c.input.limits);
  EXPECT_EQ(a.status, Status::kSuccess) << a.message;
  c.allocated = a.durations;
  return c;
}

Eigen::AlignedBox2d Box(double x0, double y0, double x1, double y1) {
  return Eigen::AlignedBox2d(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1));
}

// An L through a doorway, and a staircase of three boxes with tight corners.
std::vector<Case> Corridors() {
  std::vector<Case> cases;
  cases.push_back(MakeCase({Box(0, 0, 3, 1), Box(2, 0, 3, 3)}, {0.5, 0.5}, {2.5, 2.5}));
  cases.push_back(MakeCase({Box(0, 0, 2, 0.6), Box(1.6, 0, 2.2, 2.0), Box(1.6, 1.5, 4, 2.0)},
                           {0.3, 0.3}, {3.7, 1.75}));
  return cases;
}

class TimeOptimizerTest : public ::testing::Test {
 protected:
  TimeOptimizationProblem Problem(Case& c) const {
    c.input.corridor = &c.corridor;
    TimeOptimizationProblem p;
    p.formulation = &formulation_;
    p.input = &c.input;
    p.solver = solver_.get();
    p.settings.eps_abs = p.settings.eps_rel = 1e-8;
    p.allocated = c.allocated;
    return p;
  }
  bool Feasible(const TimeOptimizationProblem& p, const std::vector<double>& durations) const {
    return formulation_.Optimize(*p.input, durations, *p.solver, p.settings).status ==
           Status::kSuccess;
  }

  BezierCorridorTrajectoryFormulation formulation_;  // no retries of its own
  std::unique_ptr<QpSolver> solver_ = QpSolverRegistry().Create("ipm");
};

double Sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

TEST_F(TimeOptimizerTest, MinScaleAgreesWithABruteForceScanOfTheFactor) {
  for (Case& c : Corridors()) {
    const TimeOptimizationProblem p = Problem(c);
    const FormulationResult r = MinScale().Optimize(p);
    ASSERT_EQ(r.status, Status::kSuccess) << r.message;
    const double s = r.qp.time_scale;
    std::printf("min_scale factor %.4f after %d solves\n", s, r.qp.tries + 1);
    // The smallest feasible factor of a geometric scan with 0.3 % steps.
    double scanned = NAN;
    for (double f = 0.2; f < 8.0; f *= 1.003) {
      if (Feasible(p, Scaled(p.allocated, f))) {
        scanned = f;
        break;
      }
    }
    ASSERT_TRUE(std::isfinite(scanned));
    EXPECT_GE(s, scanned / 1.003 / 1.0001) << "min_scale found a factor the scan calls infeasible";
    EXPECT_LE(s, scanned * 1.01) << "min_scale is more than 1 % above the scan's factor";
    // Its own answer is feasible; 1 % below it is not (the bracket's infeasible end).
    EXPECT_TRUE(Feasible(p, r.durations));
    EXPECT_FALSE(Feasible(p, Scaled(p.allocated, s / 1.01)));
  }
}

TEST_F(TimeOptimizerTest, MinTimeIsLocallyOptimalAndNeverSlowerThanMinScale) {
  for (Case& c : Corridors()) {
    const TimeOptimizationProblem p = Problem(c);
    const FormulationResult scale = MinScale().Optimize(p);
    const FormulationResult time = MinTime().Optimize(p);
    ASSERT_EQ(time.status, Status::kSuccess) << time.message;
    std::printf("ΣT: allocated %.3f s, min_scale %.3f s, min_time %.3f s (%d solves)\n",
                Sum(p.allocated), Sum(scale.durations), Sum(time.durations), time.qp.tries + 1);
    EXPECT_LE(Sum(time.durations), Sum(scale.durations) * (1.0 + 1e-12));
    // ρ = 0: shortening any one segment by 1 % must be infeasible (it would lower ΣT).
    for (std::size_t j = 0; j < time.durations.size(); ++j) {
      std::vector<double> shorter = time.durations;
      shorter[j] *= 0.99;
      EXPECT_FALSE(Feasible(p, shorter)) << "segment " << j << " can be 1 % shorter";
    }
  }
}

TEST_F(TimeOptimizerTest, MinTimeWithATimeWeightTradesTimeForSmoothness) {
  Case c = Corridors()[0];
  const TimeOptimizationProblem p = Problem(c);
  const FormulationResult fastest = MinTime().Optimize(p);
  MinTimeOptions smooth;
  // ρ large enough that J matters: at the fastest answer ρ·J equals ΣT.
  smooth.time_weight = Sum(fastest.durations) / fastest.cost;
  const FormulationResult r = MinTime(smooth).Optimize(p);
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  const auto objective = [&](const FormulationResult& x) {
    return Sum(x.durations) + smooth.time_weight * x.cost;
  };
  EXPECT_LT(objective(r), objective(fastest));
  EXPECT_GT(Sum(r.durations), Sum(fastest.durations));
  // Locally optimal: no single duration ±1 % lowers ΣT + ρJ among feasible neighbours.
  for (std::size_t j = 0; j < r.durations.size(); ++j) {
    for (double change : {0.99, 1.01}) {
      std::vector<double> d = r.durations;
      d[j] *= change;
      const FormulationResult n = formulation_.Optimize(*p.input, d, *p.solver, p.settings);
      if (n.status == Status::kSuccess) EXPECT_GE(objective(n), objective(r) * (1.0 - 1e-9));
    }
  }
}

// One box, rest to rest with n = 7 and boundary order 3: c0..c3 = start, c4..c7 = goal, so the
// curve is fixed and only T is free. The velocity hodograph's control points are 7(c_{i+1} −
// c_i)/T, nonzero only for i = 3: 7L/T per axis; the acceleration's are 42(c_{i+2} − 2c_{i+1} +
// c_i)/T², nonzero for i = 2, 3: ±42L/T². The hull constraints (eq. 8) hold exactly when
// T ≥ T* = max_d max(7 L_d / v_max, √(42 L_d / a_max)).
TEST_F(TimeOptimizerTest, OneBoxRestToRestMatchesTheClosedFormBound) {
  for (const Eigen::Vector2d goal : {Eigen::Vector2d(3.5, 0.5), Eigen::Vector2d(0.9, 0.7)}) {
    Case c = MakeCase({Box(0, 0, 4, 1)}, {0.5, 0.5}, goal);
    const TimeOptimizationProblem p = Problem(c);
    double bound = 0.0;
    for (int d = 0; d < 2; ++d) {
      const double l = std::abs(goal[d] - 0.5);
      bound = std::max({bound, 7.0 * l / 0.25, std::sqrt(42.0 * l / 0.25)});
    }
    const FormulationResult r = MinTime().Optimize(p);
    ASSERT_EQ(r.status, Status::kSuccess) << r.message;
    ASSERT_EQ(r.durations.size(), 1u);
    EXPECT_GE(r.durations[0], bound * (1.0 - 1e-6));
    EXPECT_LE(r.durations[0], bound * 1.011);
  }
}

TEST_F(TimeOptimizerTest, ScaleRetryMultipliesUntilFeasibleAndReportsItsSolves) {
  Case c = Corridors()[1];
  const TimeOptimizationProblem p = Problem(c);
  ScaleRetryOptions o;
  o.factor = 1.5;
  o.max_tries = 10;
  const FormulationResult r = ScaleRetry(o).Optimize(p);
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  EXPECT_NEAR(r.qp.time_scale, std::pow(1.5, r.qp.tries), 1e-9);
  if (r.qp.tries > 0) {
    EXPECT_FALSE(Feasible(p, Scaled(p.allocated, std::pow(1.5, r.qp.tries - 1))));
  }
  // No retries allowed: the infeasible first answer comes back as it is.
  o.max_tries = 0;
  const FormulationResult once = ScaleRetry(o).Optimize(p);
  EXPECT_EQ(once.qp.tries, 0);
  EXPECT_EQ(once.status == Status::kSuccess, Feasible(p, p.allocated));
}

// A clock that stands still until the first answer is accepted, then jumps an hour: the
// deadline (1 s) passes exactly after the first verified answer, however fast the solves are.
bool g_jumped = false;
Deadline::Clock::time_point JumpingNow() {
  return Deadline::Clock::time_point{} + (g_jumped ? std::chrono::hours(2) : std::chrono::hours(1));
}

TEST_F(TimeOptimizerTest, ADeadlineAfterTheFirstVerifiedAnswerReturnsThatAnswer) {
  for (Case& c : Corridors()) {
    TimeOptimizationProblem p = Problem(c);
    const FormulationResult unlimited_scale = MinScale().Optimize(p);
    const FormulationResult unlimited_time = MinTime().Optimize(p);
    ASSERT_EQ(unlimited_time.status, Status::kSuccess) << unlimited_time.message;
    ASSERT_FALSE(unlimited_time.time_limited);
    for (const char* which : {"min_scale", "min_time"}) {
      g_jumped = false;
      p.settings.deadline = Deadline::After(1.0, &JumpingNow);
      p.accept = [](const FormulationResult&) {
        g_jumped = true;
        return true;
      };
      const bool scale = std::string(which) == "min_scale";
      const FormulationResult r = scale ? MinScale().Optimize(p) : MinTime().Optimize(p);
      ASSERT_EQ(r.status, Status::kSuccess) << which << ": " << r.message;
      EXPECT_TRUE(r.time_limited) << which;
      EXPECT_NE(r.message.find("ran out after"), std::string::npos) << which << ": " << r.message;
      EXPECT_NE(r.message.find("kept the best verified answer"), std::string::npos) << r.message;
      // A valid answer, only slower: feasible, never faster than the unlimited search's.
      EXPECT_TRUE(Feasible(Problem(c), r.durations)) << which;
      const double unlimited = Sum((scale ? unlimited_scale : unlimited_time).durations);
      EXPECT_GE(Sum(r.durations), unlimited * (1.0 - 1e-12)) << which;
      // It stopped: fewer solves than the unlimited search.
      EXPECT_LT(r.qp.tries, (scale ? unlimited_scale : unlimited_time).qp.tries) << which;
    }
  }
}

TEST_F(TimeOptimizerTest, AnExpiredDeadlineEndsWithTimeLimitAndNoAnswer) {
  Case c = Corridors()[0];
  TimeOptimizationProblem p = Problem(c);
  p.settings.deadline = Deadline::After(0.0);
  const FormulationResult single = SingleSolve().Optimize(p);
  EXPECT_EQ(single.status, Status::kTimeLimit) << single.message;
  EXPECT_TRUE(single.time_limited);
  const FormulationResult scale = MinScale().Optimize(p);
  EXPECT_EQ(scale.status, Status::kTimeLimit) << scale.message;
  EXPECT_TRUE(scale.time_limited);
  EXPECT_NE(scale.message.find("without a verified answer"), std::string::npos) << scale.message;
}

// The retiming ratio of a one-segment rest-to-rest line (c0..c3 = start, c4..c7 = goal): its
// velocity control points are 0 but 7L/T, its acceleration ones ±42L/T² (the closed form
// above), so σ = max(7L/(T v_max), √(42L/(T² a_max))). Along a diagonal the per-axis ratio is
// 1/√2 of the Euclidean one (the 16-gon has vertices on the diagonals).
TEST(RetimingRatios, MatchTheClosedFormOfARestToRestLine) {
  const double L = 2.0, T = 100.0, v = 0.25, a = 0.25;
  for (const bool diagonal : {false, true}) {
    const Eigen::Vector2d direction =
        diagonal ? Eigen::Vector2d(1.0, 1.0).normalized() : Eigen::Vector2d(1.0, 0.0);
    Eigen::MatrixXd points = Eigen::MatrixXd::Zero(2, 8);
    for (int i = 4; i < 8; ++i) points.col(i) = L * direction;
    const BezierTrajectory line({BezierSegment(points, T)});
    KinematicLimits limits;
    limits.v_max = v;
    limits.a_max = a;
    const double euclidean = std::max(7.0 * L / (T * v), std::sqrt(42.0 * L / (T * T * a)));
    limits.norm = LimitNorm::kAxis;
    const double axis_expected =
        diagonal ? std::max(7.0 * L / (T * v) / std::sqrt(2.0),
                            std::sqrt(42.0 * L / (T * T * a) / std::sqrt(2.0)))
                 : euclidean;
    EXPECT_NEAR(RetimingRatios(line, limits).at(0), axis_expected, 1e-12) << diagonal;
    limits.norm = LimitNorm::kEuclidean;
    limits.polygon_sides = 16;
    EXPECT_NEAR(RetimingRatios(line, limits).at(0), euclidean, 1e-12) << diagonal;
  }
}

TEST_F(TimeOptimizerTest, MinTimeWithinASolveBudgetReturnsAVerifiedAnswer) {
  Case c = Corridors()[1];
  const TimeOptimizationProblem p = Problem(c);
  const FormulationResult unlimited = MinTime().Optimize(p);
  MinTimeOptions o;
  o.max_solves = 12;
  const FormulationResult r = MinTime(o).Optimize(p);
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  EXPECT_TRUE(Feasible(p, r.durations));
  EXPECT_LE(r.qp.tries + 1, 12);
  EXPECT_GE(Sum(r.durations), Sum(unlimited.durations) * (1.0 - 1e-12));
  EXPECT_LE(Sum(r.durations), Sum(MinScale().Optimize(p).durations) * (1.0 + 1e-12));
}

// A backend that cannot take the problem at any durations (as nlopt beyond its variable
// limit): the time optimisers stop after the first solve instead of scanning factors.
class RefusingSolver final : public QpSolver {
 public:
  std::string name() const override { return "refusing"; }
  QpCapabilities capabilities() const override { return QpCapabilities{}; }
  mutable int calls = 0;

 protected:
  QpSolution DoSolve(const QpProblem&, const QpSettings&) const override {
    ++calls;
    QpSolution s;
    s.status = Status::kUnsupported;
    s.message = "refusing: too many variables";
    return s;
  }
};

TEST_F(TimeOptimizerTest, AFailureOtherDurationsCannotChangeEndsTheSearch) {
  Case c = Corridors()[0];
  TimeOptimizationProblem p = Problem(c);
  RefusingSolver refusing;
  p.solver = &refusing;
  const FormulationResult scale = MinScale().Optimize(p);
  EXPECT_EQ(scale.status, Status::kUnsupported) << scale.message;
  EXPECT_EQ(refusing.calls, 1);
  EXPECT_NE(scale.message.find("too many variables"), std::string::npos) << scale.message;
  refusing.calls = 0;
  const FormulationResult retry = ScaleRetry().Optimize(p);
  EXPECT_EQ(retry.status, Status::kUnsupported);
  EXPECT_EQ(refusing.calls, 1);
}

}  // namespace
}  // namespace trajlab
