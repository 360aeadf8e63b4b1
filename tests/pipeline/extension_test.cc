// docs/extending.md, proved: a path search, a time allocator and a QP backend written in this
// test binary, registered with one Add() call each, read their own keys from a config and run
// through the whole pipeline like the built-in types; their keys are checked and documented
// the same way.
#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/pipeline/pipeline.h"
#include "bench/pipeline/pipeline_config.h"
#include "core/config/config_value.h"
#include "frontends/search/line_of_sight.h"
#include "frontends/search/search_registry.h"
#include "solvers/qp/qp_registry.h"
#include "timealloc/time_allocator_registry.h"

namespace trajlab {
namespace {

// A search that accepts only the straight segment from start to goal: its two end cells when
// the segment's supercover is free and not longer than max_length_m, else infeasible.
class StraightLineSearch final : public PathSearch {
 public:
  explicit StraightLineSearch(double max_length_m) : max_length_m_(max_length_m) {}
  std::string name() const override { return "straight_line"; }

 protected:
  SearchResult DoSearch(const GridMap& map, Cell start, Cell goal,
                        const Deadline& /*deadline*/) const override {
    SearchResult result;
    const double length = std::hypot(goal.x - start.x, goal.y - start.y) * map.resolution();
    const bool free = SupercoverIsFree(start.x, start.y, goal.x, goal.y,
                                       [&](int x, int y) { return map.IsFree({x, y}); });
    if (!free || length > max_length_m_) {
      result.status = Status::kInfeasible;
      result.message = free ? "the straight segment is longer than max_length"
                            : "no line of sight from start to goal";
      return result;
    }
    result.status = Status::kSuccess;
    result.cells = {start, goal};
    return result;
  }

 private:
  double max_length_m_;
};

// Constant speed: every segment at speed_fraction × v_max.
struct ConstantSpeedOptions : TimeAllocatorOptions {
  double speed_fraction = 1.0;  // in (0, 1]
  bool IsValid(std::string* why) const {
    if (!TimeAllocatorOptions::IsValid(why)) return false;
    if (!(speed_fraction > 0.0 && speed_fraction <= 1.0)) {
      *why = "speed_fraction must be in (0, 1]";
      return false;
    }
    return true;
  }
};

class ConstantSpeedAllocator final : public TimeAllocatorWithOptions<ConstantSpeedOptions> {
 public:
  using TimeAllocatorWithOptions<ConstantSpeedOptions>::TimeAllocatorWithOptions;
  std::string name() const override { return "constant_speed"; }

 protected:
  void DoAllocate(const Eigen::Ref<const Eigen::MatrixXd>& /*waypoints*/,
                  const std::vector<double>& segment_lengths, const KinematicLimits& limits,
                  AllocationResult* result) const override {
    for (double length : segment_lengths) {
      result->durations.push_back(length / (options().speed_fraction * limits.v_max));
    }
  }
};

// A backend that hands every problem to ipm and counts the calls.
std::atomic<int> delegated_solves{0};

class CountingIpm final : public QpSolver {
 public:
  std::string name() const override { return "counting_ipm"; }
  QpCapabilities capabilities() const override { return inner_->capabilities(); }

 protected:
  QpSolution DoSolve(const QpProblem& problem, const QpSettings& settings) const override {
    ++delegated_solves;
    QpSolution solution = inner_->Solve(problem, settings);
    solution.backend = name();
    return solution;
  }

 private:
  std::unique_ptr<QpSolver> inner_ = QpSolverRegistry().Create("ipm");
};

class ExtensionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    PathSearchRegistry().Add({"straight_line", "the straight segment or nothing",
                              [](ConfigReader& r) -> std::unique_ptr<PathSearch> {
                                const double max_length =
                                    r.Number("max_length", 100.0, NumberRange::Positive(), "m",
                                             "longest accepted segment");
                                return std::make_unique<StraightLineSearch>(max_length);
                              }});
    TimeAllocatorRegistry().Add(
        {"constant_speed", "every segment at a fraction of v_max",
         [](ConfigReader& r) -> std::unique_ptr<TimeAllocator> {
           ConstantSpeedOptions o;
           o.speed_fraction = r.Number("speed_fraction", o.speed_fraction,
                                       NumberRange::Positive(), "", "fraction of v_max");
           r.RequireValid(o);
           return std::make_unique<ConstantSpeedAllocator>(o);
         }});
    QpSolverRegistry().Add({"counting_ipm", "ipm, counted",
                            [](ConfigReader&) { return std::make_unique<CountingIpm>(); }});
  }
  void TearDown() override {
    PathSearchRegistry().Remove("straight_line");
    TimeAllocatorRegistry().Remove("constant_speed");
    QpSolverRegistry().Remove("counting_ipm");
  }

  static std::string Config(const std::string& search, const std::string& timealloc,
                            const std::string& qp) {
    return "name: extension\n"
           "robot: {radius: 0.2, v_max: 0.25, a_max: 0.25}\n"
           "search: " + search + "\n"
           "simplify: {type: line_of_sight}\n"
           "corridor: {type: box_inflation}\n"
           "timealloc: " + timealloc + "\n"
           "formulation: {type: bezier_corridor, time_scaling_retry: {factor: 1.5, max_tries: 8}}\n"
           "qp: " + qp + "\n";
  }

  // An empty 6 m × 4 m room at 0.05 m.
  static GridMap Room() { return GridMap(120, 80, 0.05, Eigen::Vector2d::Zero()); }
};

TEST_F(ExtensionTest, TypesRegisteredOutsideTheTreeRunThroughAConfig) {
  const std::string text = Config("{type: straight_line, max_length: 20}",
                                  "{type: constant_speed, speed_fraction: 0.5}",
                                  "{type: counting_ipm, eps_abs: 1.0e-8, eps_rel: 1.0e-8}");
  const Pipeline pipeline = Pipeline::FromConfig(ParseConfigText(text, "extension.yaml"));
  const PreparedMap prepared = pipeline.Prepare(Room());
  const Eigen::Vector2d start(1.0, 1.0), goal(5.0, 3.0);
  delegated_solves = 0;
  const PlanResult r = pipeline.Plan(prepared, start, goal);
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  EXPECT_TRUE(r.verification_passed) << r.verification_failure;

  // The search's two cells, and its type in the stage record.
  ASSERT_EQ(r.search.cells.size(), 2u);
  EXPECT_EQ(r.search.cells.front(), prepared.map.WorldToCell(start));
  EXPECT_EQ(r.search.cells.back(), prepared.map.WorldToCell(goal));
  EXPECT_EQ(r.stage("search").type, "straight_line");

  // The allocator's rule, by hand: T_j = |segment j| / (0.5 · 0.25 m/s).
  ASSERT_EQ(r.allocation.durations.size(), static_cast<std::size_t>(r.segment_points.cols() - 1));
  for (Eigen::Index j = 0; j + 1 < r.segment_points.cols(); ++j) {
    const double length = (r.segment_points.col(j + 1) - r.segment_points.col(j)).norm();
    EXPECT_NEAR(r.allocation.durations[j], length / 0.125, 1e-12) << j;
  }

  // The backend was called (once per try), and gives what ipm itself gives.
  EXPECT_EQ(delegated_solves.load(), r.qp.tries + 1);
  EXPECT_EQ(r.qp.solution.backend, "counting_ipm");
  const std::string ipm_text = Config("{type: straight_line, max_length: 20}",
                                      "{type: constant_speed, speed_fraction: 0.5}",
                                      "{type: ipm, eps_abs: 1.0e-8, eps_rel: 1.0e-8}");
  const Pipeline ipm = Pipeline::FromConfig(ParseConfigText(ipm_text, "ipm.yaml"));
  const PlanResult reference = ipm.Plan(ipm.Prepare(Room()), start, goal);
  ASSERT_EQ(reference.status, Status::kSuccess) << reference.message;
  ASSERT_EQ(reference.qp.solution.x.size(), r.qp.solution.x.size());
  EXPECT_EQ((reference.qp.solution.x - r.qp.solution.x).lpNorm<Eigen::Infinity>(), 0.0);

  // The type's own limit is honoured: a 4.5 m segment with max_length 3 is refused.
  const Pipeline short_reach = Pipeline::FromConfig(ParseConfigText(
      Config("{type: straight_line, max_length: 3}", "{type: constant_speed}", "{type: ipm}"),
      "short.yaml"));
  const PlanResult refused = short_reach.Plan(short_reach.Prepare(Room()), start, goal);
  EXPECT_EQ(refused.status, Status::kInfeasible);
  EXPECT_EQ(refused.failed_stage, "search");
  EXPECT_NE(refused.message.find("longer than max_length"), std::string::npos) << refused.message;
}

TEST_F(ExtensionTest, TheirKeysAreCheckedAndDocumentedLikeBuiltInOnes) {
  auto error_of = [](const std::string& text) {
    try {
      ReadPipelineConfig(ParseConfigText(text, "extension.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_EQ(error_of(Config("{type: straight_line}", "{type: constant_speed, speed_fractio: 0.5}",
                            "{type: ipm}")),
            "extension.yaml:6:50: unknown key 'speed_fractio' in timealloc; allowed: factor, "
            "speed_fraction, type");
  EXPECT_EQ(error_of(Config("{type: straight_line}", "{type: constant_speed, speed_fraction: 2}",
                            "{type: ipm}")),
            "extension.yaml:6:12: timealloc: speed_fraction must be in (0, 1]");
  EXPECT_EQ(error_of(Config("{type: straight_line, max_length: -1}", "{type: constant_speed}",
                            "{type: ipm}")),
            "extension.yaml:3:43: search.max_length: -1 is out of range (allowed: > 0)");
  // The unknown-type message and the generated reference list the new types.
  EXPECT_NE(error_of(Config("{type: bfs}", "{type: constant_speed}", "{type: ipm}"))
                .find("jps, theta_star, straight_line"),
            std::string::npos);
  const std::string reference = PipelineConfigMarkdown();
  EXPECT_NE(reference.find("### `search[straight_line]`"), std::string::npos);
  EXPECT_NE(reference.find("| `speed_fraction` | number | `1` |"), std::string::npos);
  EXPECT_NE(reference.find("counting_ipm"), std::string::npos);
}

}  // namespace
}  // namespace trajlab
