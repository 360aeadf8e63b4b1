// The pipeline end to end: the paper's configuration and its ablations on a generated home
// and on turtlebot3_world, checked against truths computed here (map lookups, Gauss–Legendre
// energies, brute-force turn counts, the boxes themselves), plus every failure path.
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/config_value.h"
#include "core/home_generator.h"
#include "core/map_io/load_map.h"
#include "bench/pipeline/pipeline.h"
#include "bench/pipeline/plan_json.h"
#include "bench/pipeline/stage_options.h"
#include "solvers/formulation/bezier_corridor_formulation.h"
#include "solvers/qp/equality_projection.h"
#include "solvers/qp/qp_registry.h"

namespace trajlab {
namespace {

const std::string kSourceDir = TRAJLAB_SOURCE_DIR;
const std::string kPaper = kSourceDir + "/configs/paper.yaml";

ConfigValue PaperTree() { return LoadConfigFile(kPaper); }

void Set(ConfigValue* tree, const std::string& path, const std::string& value) {
  tree->SetPath(path, ConfigValue::Scalar(value, {"test", 0, 0}));
}

struct Home {
  HomeEnvironment env;
  Eigen::Vector2d start, goal;
};

const Home& TheHome() {
  static const Home home = [] {
    HomeGeneratorOptions options;  // 10 m × 10 m at 0.05 m
    options.obstacle_count = 24;
    options.seed = 1;
    const HomeGeneratorResult generated = GenerateHome(options);
    if (generated.status != Status::kSuccess) throw std::runtime_error(generated.message);
    const StartGoalResult query = PickStartGoalAcrossHome(generated.home);
    if (query.status != Status::kSuccess) throw std::runtime_error(query.message);
    return Home{generated.home, query.start, query.goal};
  }();
  return home;
}

// ∫ f over [0, T] of every segment by 5-point Gauss–Legendre (exact for polynomials of degree
// ≤ 9, so for ‖p⁽ʳ⁾‖² of a degree-7 trajectory and r ≥ 3).
double GaussEnergy(const PolynomialTrajectory& t, int order) {
  const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                       0.9061798459386640};
  const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                       0.2369268850561891, 0.2369268850561891};
  double total = 0.0;
  for (int s = 0; s < t.num_segments(); ++s) {
    const double T = t.duration(s);
    for (int i = 0; i < 5; ++i) {
      total += 0.5 * T * w[i] * t.EvaluateSegment(s, 0.5 * T * (x[i] + 1.0), order).squaredNorm();
    }
  }
  return total;
}

// Steep turns of a polyline by the definition (heading change ≥ 30° at a vertex, merge 0).
int BruteForceSteepTurns(const Eigen::Matrix2Xd& p) {
  int turns = 0;
  for (Eigen::Index i = 1; i + 1 < p.cols(); ++i) {
    const Eigen::Vector2d a = p.col(i) - p.col(i - 1);
    const Eigen::Vector2d b = p.col(i + 1) - p.col(i);
    const double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    if (std::abs(angle) >= M_PI / 6.0 - 1e-12) ++turns;
  }
  return turns;
}

void ExpectFinite(double value, const char* name) {
  EXPECT_TRUE(std::isfinite(value)) << name << " = " << value;
}

// The checks every successful plan must pass, against independent truth.
void ExpectSoundPlan(const PlanResult& r, const PreparedMap& prepared, const PipelineConfig& c) {
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  EXPECT_TRUE(r.failed_stage.empty());
  ASSERT_EQ(r.stages.size(), StageNames().size());
  for (const StageRecord& s : r.stages) {
    if (s.stage == "corridor" && !c.corridor.enabled()) {
      EXPECT_FALSE(s.ran);
      continue;
    }
    EXPECT_TRUE(s.ran) << s.stage;
    EXPECT_EQ(s.status, Status::kSuccess) << s.stage << ": " << s.message;
    EXPECT_GE(s.time_s, 0.0) << s.stage;
  }
  ASSERT_TRUE(r.has_trajectory());
  const PolynomialTrajectory& t = r.trajectory;
  const bool bezier = c.formulation.type == "bezier_corridor";

  // Verification (issue 5 tolerances).
  ASSERT_TRUE(r.verified);
  EXPECT_TRUE(r.verification_passed) << r.verification_failure;
  const TrajectoryVerificationReport& v = r.verification;
  EXPECT_LE(v.sampled.spacing_s, 1e-3);
  EXPECT_LE(v.max_jump.maxCoeff(), 1e-6);
  if (bezier) {
    EXPECT_TRUE(v.has_boxes);
    EXPECT_LE(v.exact.corridor_violation_m, 1e-5);
    EXPECT_LE(v.exact.velocity.axis_ratio(), 1.0 + 1e-4);
    EXPECT_LE(v.exact.acceleration.axis_ratio(), 1.0 + 1e-4);
    EXPECT_GE(v.sampled.min_clearance_m, 0.0);
  }

  // Independent: ends at rest at start and goal.
  EXPECT_LE((t.Evaluate(0.0) - r.start).norm(), 1e-6);
  EXPECT_LE((t.Evaluate(t.total_duration()) - r.goal).norm(), 1e-6);
  EXPECT_LE(t.Evaluate(0.0, 1).norm(), 1e-6);
  EXPECT_LE(t.Evaluate(t.total_duration(), 1).norm(), 1e-6);
  // Independent: samples in free cells of the map, inside the boxes' union, within limits.
  const KinematicLimits& limits = c.robot.limits;
  const int samples = static_cast<int>(t.total_duration() / 0.005) + 2;
  double sampled_length = 0.0;
  Eigen::Vector2d previous = t.Evaluate(0.0);
  for (int i = 0; i < samples; ++i) {
    const double time = t.total_duration() * i / (samples - 1);
    const Eigen::Vector2d p = t.Evaluate(time);
    sampled_length += (p - previous).norm();
    previous = p;
    if (!bezier) continue;
    const Cell cell = prepared.map.WorldToCell(p);
    ASSERT_TRUE(prepared.map.IsFree(cell)) << "t = " << time << " at (" << p.transpose() << ")";
    bool inside = false;
    for (const Eigen::AlignedBox2d& box : r.corridor.corridor.boxes) {
      inside = inside || ((p.array() >= box.min().array() - 1e-5).all() &&
                          (p.array() <= box.max().array() + 1e-5).all());
    }
    ASSERT_TRUE(inside) << "t = " << time;
    const Eigen::Vector2d vel = t.Evaluate(time, 1);
    const Eigen::Vector2d acc = t.Evaluate(time, 2);
    ASSERT_LE(vel.cwiseAbs().maxCoeff(), limits.v_max * (1.0 + 1e-4)) << "t = " << time;
    ASSERT_LE(acc.cwiseAbs().maxCoeff(), limits.a_max * (1.0 + 1e-4)) << "t = " << time;
  }

  // Metrics: finite, and equal to independent computations.
  const PlanMetrics& m = r.metrics;
  for (const auto& [name, value] :
       std::vector<std::pair<const char*, double>>{{"cost", m.cost},
                                                   {"snap_energy", m.snap_energy},
                                                   {"jerk_energy", m.jerk_energy},
                                                   {"duration_s", m.duration_s},
                                                   {"length_m", m.length_m},
                                                   {"path_length_m", m.path_length_m},
                                                   {"overshoot_m", m.overshoot_m},
                                                   {"min_clearance_m", m.min_clearance_m},
                                                   {"velocity_axis_ratio", m.velocity_axis_ratio},
                                                   {"velocity_norm_ratio", m.velocity_norm_ratio},
                                                   {"acceleration_axis_ratio",
                                                    m.acceleration_axis_ratio},
                                                   {"acceleration_norm_ratio",
                                                    m.acceleration_norm_ratio},
                                                   {"continuity_max_jump", m.continuity_max_jump},
                                                   {"boundary_error", m.boundary_error}}) {
    ExpectFinite(value, name);
  }
  if (bezier) ExpectFinite(m.corridor_violation_m, "corridor_violation_m");
  EXPECT_NEAR(m.snap_energy, GaussEnergy(t, 4), 1e-8 * m.snap_energy);
  EXPECT_NEAR(m.jerk_energy, GaussEnergy(t, 3), 1e-8 * m.jerk_energy);
  EXPECT_NEAR(m.cost, GaussEnergy(t, CreateFormulation(c.formulation)->traits().derivative_order), 1e-6 * m.cost);
  EXPECT_NEAR(m.length_m, sampled_length, 1e-4 * m.length_m);
  EXPECT_DOUBLE_EQ(m.duration_s, t.total_duration());
  // Per-axis limits allow a speed of at most √2 v_max: a lower bound on the duration.
  EXPECT_GE(m.duration_s, (r.goal - r.start).norm() / (std::sqrt(2.0) * limits.v_max));
  EXPECT_GE(m.length_m, (r.goal - r.start).norm() - 1e-9);
  Eigen::Matrix2Xd polyline(2, r.simplified.waypoints.size());
  for (std::size_t i = 0; i < r.simplified.waypoints.size(); ++i) {
    polyline.col(i) = r.simplified.waypoints[i];
  }
  polyline.col(0) = r.start;
  polyline.col(polyline.cols() - 1) = r.goal;
  EXPECT_EQ(m.steep_turns, BruteForceSteepTurns(polyline));
  EXPECT_GE(m.smooth_turns, 0);
  EXPECT_EQ(m.segments, t.num_segments());
  EXPECT_EQ(static_cast<int>(r.durations.size()), t.num_segments());
  EXPECT_GT(r.qp.variables, 0);
  EXPECT_GT(r.qp.constraints, 0);
  if (bezier) {
    EXPECT_EQ(r.corridor.corridor.size(), t.num_segments());
  }
}

TEST(Pipeline, PaperConfigOnGeneratedHome) {
  const Home& home = TheHome();
  const Pipeline pipeline = Pipeline::FromFile(kPaper);
  const PreparedMap prepared = pipeline.Prepare(home.env.map);
  EXPECT_EQ(prepared.inflated.width(), home.env.map.width());
  const PlanResult r = pipeline.Plan(prepared, home.start, home.goal);
  ExpectSoundPlan(r, prepared, pipeline.config());
  EXPECT_FALSE(r.control_points.empty());
  EXPECT_GE(r.corridor_boxes_generated, r.corridor.corridor.size());
  // The search ran on the inflated map: every path cell is free there.
  for (const Cell& cell : r.search.cells) ASSERT_TRUE(prepared.inflated.IsFree(cell));
}

// The free point with clearance ≥ `clearance` nearest to `target` (brute force).
Eigen::Vector2d FreePointNear(const PreparedMap& p, const Eigen::Vector2d& target,
                              double clearance) {
  Eigen::Vector2d best = target;
  double best_distance = INFINITY;
  for (int y = 0; y < p.map.height(); ++y) {
    for (int x = 0; x < p.map.width(); ++x) {
      if (!p.inflated.IsFree(x, y) || p.field.DistanceToBlocked({x, y}) < clearance) continue;
      const Eigen::Vector2d c = p.map.CellCenter({x, y});
      if ((c - target).norm() < best_distance) {
        best_distance = (c - target).norm();
        best = c;
      }
    }
  }
  return best;
}

TEST(Pipeline, PaperConfigAndMinSnapOnTurtlebot3World) {
  LoadMapOptions options;
  options.ros.keep_unknown = true;
  const ReadResult<GridMap> loaded =
      LoadMap(std::string(TRAJLAB_TEST_DATA_DIR) + "/rosmaps/turtlebot3_world/map.yaml", options);
  ASSERT_TRUE(loaded.ok()) << loaded.message;
  ASSERT_GT(loaded.value.Count(Occupancy::kUnknown), 0u);
  const Pipeline pipeline = Pipeline::FromFile(kPaper);
  const PreparedMap prepared = pipeline.Prepare(loaded.value);
  EXPECT_EQ(prepared.map.Count(Occupancy::kUnknown), 0u);  // unknown: occupied
  EXPECT_EQ(prepared.map.Count(Occupancy::kOccupied),
            loaded.value.Count(Occupancy::kOccupied) + loaded.value.Count(Occupancy::kUnknown));
  const Eigen::Vector2d start = FreePointNear(prepared, {-1.6, -0.6}, 0.3);
  const Eigen::Vector2d goal = FreePointNear(prepared, {1.6, 0.6}, 0.3);
  const PlanResult r = pipeline.Plan(prepared, start, goal);
  ExpectSoundPlan(r, prepared, pipeline.config());

  // The min_snap ablation on the same query runs, and passes through its waypoints.
  const Pipeline min_snap =
      Pipeline::FromFile(kSourceDir + "/configs/ablations/min_snap_waypoints.yaml");
  const PlanResult m = min_snap.Plan(min_snap.Prepare(loaded.value), start, goal);
  ExpectSoundPlan(m, prepared, min_snap.config());
  EXPECT_FALSE(m.has_corridor());
  EXPECT_TRUE(m.control_points.empty());
  ASSERT_EQ(m.segment_points.cols(), m.trajectory.num_segments() + 1);
  for (int j = 0; j <= m.trajectory.num_segments(); ++j) {
    EXPECT_LE((m.trajectory.Evaluate(m.trajectory.start_time(j)) - m.segment_points.col(j)).norm(),
              1e-6)
        << "knot " << j;
  }
  // Same query, same path: min_snap's waypoints are the paper run's simplified path.
  EXPECT_EQ(m.simplified.cells.size(), r.simplified.cells.size());
}

TEST(Pipeline, AblationsOnGeneratedHome) {
  const Home& home = TheHome();
  for (const char* name : {"uniform_timealloc", "search_jps", "search_theta_star",
                           "min_snap_waypoints", "qp_ipopt"}) {
    SCOPED_TRACE(name);
    const Pipeline pipeline =
        Pipeline::FromFile(kSourceDir + "/configs/ablations/" + name + ".yaml");
    const PreparedMap prepared = pipeline.Prepare(home.env.map);
    const PlanResult r = pipeline.Plan(prepared, home.start, home.goal);
    ExpectSoundPlan(r, prepared, pipeline.config());
    if (std::string(name) == "search_theta_star") {
      // Vertices only from the search; the corridor got a densified chain through them.
      EXPECT_LT(r.search.cells.size(), r.dense_path.size());
      EXPECT_EQ(r.dense_path.front(), r.search.cells.front());
      EXPECT_EQ(r.dense_path.back(), r.search.cells.back());
    }
  }
}

TEST(Pipeline, RefineUsesTheFormulationAsItsCost) {
  const Home& home = TheHome();
  ConfigValue tree = PaperTree();
  Set(&tree, "timealloc.type", "refine");
  Set(&tree, "timealloc.max_evaluations", "12");
  Set(&tree, "timealloc.time_weight", "0.001");
  // The cost of T is the formulation's optimum from T (with its own retries, so that it is
  // defined at the trapezoidal guess, which the corridor's limits make infeasible here).
  Set(&tree, "formulation.time_scaling_retry.max_tries", "6");
  Set(&tree, "timeopt.type", "single");
  const Pipeline pipeline = Pipeline::FromConfig(tree);
  const PreparedMap prepared = pipeline.Prepare(home.env.map);
  const PlanResult r = pipeline.Plan(prepared, home.start, home.goal);
  ASSERT_EQ(r.stage("timealloc").status, Status::kSuccess) << r.stage("timealloc").message;
  EXPECT_GT(r.allocation.cost_evaluations, 1);
  EXPECT_LE(r.allocation.cost_evaluations, 12);
  // J(T) = cost(T) + ρ ΣT is never worse than at the initial guess.
  ASSERT_TRUE(std::isfinite(r.allocation.objective)) << r.allocation.message;
  EXPECT_LE(r.allocation.objective, r.allocation.initial_objective);
}

TEST(Pipeline, PlanIsThreadSafeAndDeterministic) {
  const Home& home = TheHome();
  const Pipeline pipeline = Pipeline::FromFile(kPaper);
  const PreparedMap prepared = pipeline.Prepare(home.env.map);
  const PlanResult reference = pipeline.Plan(prepared, home.start, home.goal);
  ASSERT_EQ(reference.status, Status::kSuccess) << reference.message;
  std::vector<double> costs(4, 0.0);
  std::vector<std::thread> threads;
  for (int i = 0; i < 2; ++i) {
    threads.emplace_back([&, i] {
      for (int k = 0; k < 2; ++k) {
        costs[2 * i + k] = pipeline.Plan(prepared, home.start, home.goal).metrics.cost;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (double cost : costs) EXPECT_EQ(cost, reference.metrics.cost);
}

TEST(Pipeline, WorkspaceReuseGivesTheSameResults) {
  const Home& home = TheHome();
  const Pipeline astar = Pipeline::FromFile(kPaper);
  const Pipeline jps = Pipeline::FromFile(kSourceDir + "/configs/ablations/search_jps.yaml");
  const PreparedMap prepared = astar.Prepare(home.env.map);
  const PlanResult astar_fresh = astar.Plan(prepared, home.start, home.goal);
  const PlanResult jps_fresh = jps.Plan(prepared, home.start, home.goal);
  ASSERT_EQ(astar_fresh.status, Status::kSuccess) << astar_fresh.message;
  ASSERT_EQ(jps_fresh.status, Status::kSuccess) << jps_fresh.message;
  PlanWorkspace workspace;
  // Alternating pipelines on one workspace: each call must use its own pipeline's stages.
  for (int round = 0; round < 2; ++round) {
    const PlanResult a = astar.Plan(prepared, home.start, home.goal, &workspace);
    const PlanResult j = jps.Plan(prepared, home.start, home.goal, &workspace);
    EXPECT_EQ(a.metrics.cost, astar_fresh.metrics.cost);
    EXPECT_EQ(j.metrics.cost, jps_fresh.metrics.cost);
    EXPECT_EQ(a.search.cells, astar_fresh.search.cells);
    EXPECT_EQ(j.search.cells, jps_fresh.search.cells);
    EXPECT_EQ(j.search.expansions, jps_fresh.search.expansions);
  }
  // A different query on the same workspace, and an invalid one in between.
  const PlanResult invalid = astar.Plan(prepared, {0.02, 0.02}, home.goal, &workspace);
  EXPECT_EQ(invalid.status, Status::kInvalidInput);
  const PlanResult back = astar.Plan(prepared, home.goal, home.start, &workspace);
  const PlanResult back_fresh = astar.Plan(prepared, home.goal, home.start);
  EXPECT_EQ(back.metrics.cost, back_fresh.metrics.cost);
}

TEST(Pipeline, InvalidQueriesNameWhichEndAndWhere) {
  const Home& home = TheHome();
  const Pipeline pipeline = Pipeline::FromFile(kPaper);
  const PreparedMap prepared = pipeline.Prepare(home.env.map);
  auto expect_invalid = [&](const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                            const std::string& text) {
    const PlanResult r = pipeline.Plan(prepared, start, goal);
    EXPECT_EQ(r.status, Status::kInvalidInput);
    EXPECT_EQ(r.failed_stage, "input");
    EXPECT_NE(r.message.find(text), std::string::npos) << r.message;
    EXPECT_FALSE(r.stage("search").ran);
    EXPECT_FALSE(r.has_trajectory());
  };
  expect_invalid({0.02, 0.02}, home.goal, "start (0.02, 0.02) m in cell (0, 0)");
  expect_invalid({0.02, 0.02}, home.goal, "is inside an obstacle");
  expect_invalid(home.start, {12.0, 3.0}, "goal (12, 3) m lies outside the map [0, 10] × [0, 10] m");
  // A free cell next to the outer wall: free on the map, blocked after inflation.
  const Cell near_wall{3, 100};
  ASSERT_TRUE(prepared.map.IsFree(near_wall));
  ASSERT_FALSE(prepared.inflated.IsFree(near_wall));
  expect_invalid(home.start, prepared.map.CellCenter(near_wall),
                 "is within the robot radius (0.2 m) of an obstacle");
  expect_invalid(home.start, home.start, "start and goal coincide");
  expect_invalid({NAN, 1.0}, home.goal, "not a finite point");
}

TEST(Pipeline, StartAndGoalInOneCellGiveOneSegment) {
  const Home& home = TheHome();
  for (const char* config : {"paper.yaml", "ablations/min_snap_waypoints.yaml"}) {
    SCOPED_TRACE(config);
    const Pipeline pipeline = Pipeline::FromFile(kSourceDir + "/configs/" + config);
    const PreparedMap prepared = pipeline.Prepare(home.env.map);
    const Eigen::Vector2d start = home.start + Eigen::Vector2d(-0.01, 0.005);
    const Eigen::Vector2d goal = home.start + Eigen::Vector2d(0.01, -0.005);
    ASSERT_EQ(prepared.map.WorldToCell(start), prepared.map.WorldToCell(goal));
    const PlanResult r = pipeline.Plan(prepared, start, goal);
    ExpectSoundPlan(r, prepared, pipeline.config());
    EXPECT_EQ(r.search.cells.size(), 1u);
    EXPECT_EQ(r.trajectory.num_segments(), 1);
  }
}

TEST(Pipeline, UnreachableGoalIsInfeasibleAtTheSearch) {
  GridMap split(60, 30, 0.05, Eigen::Vector2d::Zero());  // two rooms, a full wall between
  for (int y = 0; y < 30; ++y) split.Set({30, y}, Occupancy::kOccupied);
  const Pipeline pipeline = Pipeline::FromFile(kPaper);
  const PlanResult r = pipeline.Plan(pipeline.Prepare(split), {0.75, 0.75}, {2.25, 0.75});
  EXPECT_EQ(r.status, Status::kInfeasible);
  EXPECT_EQ(r.failed_stage, "search");
  EXPECT_NE(r.message.find("no path"), std::string::npos) << r.message;
  EXPECT_TRUE(r.stage("search").ran);
  for (const char* later : {"simplify", "corridor", "timealloc", "formulation", "qp"}) {
    EXPECT_FALSE(r.stage(later).ran) << later;
  }
  // The JSON of a failed run is complete: every stage and metric key is there.
  const nlohmann::json json = PlanResultToJson(r);
  EXPECT_EQ(json["status"], "infeasible");
  EXPECT_EQ(json["stages"]["qp"]["status"], "not_run");
  EXPECT_TRUE(json["metrics"]["cost"].is_null());
  EXPECT_EQ(json["metrics"].size(), PlanResultToJson(PlanResult{}).at("metrics").size());
}

TEST(Pipeline, ImpossibleTimingIsAFailureStatusNotACrash) {
  const Home& home = TheHome();
  // Durations planned for 50× the limits, and a retry far too small to recover.
  ConfigValue tree = PaperTree();
  Set(&tree, "timealloc.factor", "50");
  Set(&tree, "timeopt.type", "single");  // the formulation's own retries, not min_scale
  Set(&tree, "formulation.time_scaling_retry.factor", "1.01");
  Set(&tree, "formulation.time_scaling_retry.max_tries", "1");
  const Pipeline fast = Pipeline::FromConfig(tree);
  const PreparedMap prepared = fast.Prepare(home.env.map);
  const PlanResult r = fast.Plan(prepared, home.start, home.goal);
  EXPECT_NE(r.status, Status::kSuccess);
  EXPECT_EQ(r.failed_stage, "qp");
  EXPECT_EQ(r.status, Status::kInfeasible) << r.message;
  EXPECT_NE(r.message.find("infeasible"), std::string::npos) << r.message;
  EXPECT_EQ(r.qp.tries, 1);
  EXPECT_FALSE(r.stage("verification").ran);

  // The brief's variant: a tiny v_max. Whatever the outcome, a success must be verified.
  ConfigValue slow_tree = PaperTree();
  Set(&slow_tree, "robot.v_max", "1e-6");
  Set(&slow_tree, "timeopt.type", "single");
  Set(&slow_tree, "formulation.time_scaling_retry.max_tries", "1");
  Set(&slow_tree, "verification.max_samples", "100000");
  const Pipeline slow = Pipeline::FromConfig(slow_tree);
  const PlanResult s = slow.Plan(slow.Prepare(home.env.map), home.start, home.goal);
  if (s.has_trajectory()) {
    // Durations of ~10⁷ s: the sampled checks were thinned to max_samples, and say so.
    EXPECT_GT(s.trajectory.total_duration(), 1e6);
    EXPECT_NE(s.stage("verification").message.find("max_samples = 100000"), std::string::npos)
        << s.stage("verification").message;
    EXPECT_LE(s.verification.sampled.samples, 100001);
  }
  if (s.status == Status::kSuccess) {
    EXPECT_TRUE(s.verification_passed);
    EXPECT_LE(s.verification.exact.velocity.axis_ratio(), 1.0 + 1e-4);
  } else {
    EXPECT_FALSE(s.failed_stage.empty());
    EXPECT_FALSE(s.message.empty());
  }
}

// BuildFinalQp rebuilds the QP the backend solved last: solving it again with the config's
// backend (deterministic) gives back the plan's solution, and its objective at that point is
// the one the plan reported. The QP of a failed (infeasible) final solve is exported too.
TEST(Pipeline, FinalQpIsTheProblemTheBackendSolved) {
  const Home& home = TheHome();
  const Pipeline pipeline = Pipeline::FromFile(kPaper);
  const PreparedMap prepared = pipeline.Prepare(home.env.map);
  const PlanResult r = pipeline.Plan(prepared, home.start, home.goal);
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  QpProblem problem;
  std::string error;
  ASSERT_TRUE(pipeline.BuildFinalQp(r, &problem, &error)) << error;
  EXPECT_EQ(problem.num_variables(), r.qp.variables);
  EXPECT_EQ(problem.num_constraints(), r.qp.constraints);
  const std::unique_ptr<QpSolver> solver = CreateQpSolver(pipeline.config().qp);
  QpSolution again = solver->Solve(problem, pipeline.config().qp.settings);
  ASSERT_EQ(again.status, r.qp.solution.status) << again.message;
  // The optimizer's last step (docs/bezier_corridor.md, project_equalities).
  ASSERT_TRUE(dynamic_cast<const BezierCorridorTrajectoryFormulation&>(pipeline.formulation())
                  .options()
                  .project_equalities);
  ProjectOntoEqualityRows(problem, &again.x, &again.y);
  ASSERT_EQ(again.x.size(), r.qp.solution.x.size());
  EXPECT_EQ(again.iterations, r.qp.solution.iterations);
  EXPECT_LE((again.x - r.qp.solution.x).lpNorm<Eigen::Infinity>(),
            1e-12 * (1.0 + r.qp.solution.x.lpNorm<Eigen::Infinity>()));
  EXPECT_NEAR(problem.Objective(r.qp.solution.x), r.qp.solution.objective,
              1e-12 * (1.0 + std::abs(r.qp.solution.objective)));

  // Too little time and no retry: the exported QP is the infeasible one, and a second
  // backend (admm, not the config's ipm) certifies it infeasible as well.
  ConfigValue tree = PaperTree();
  Set(&tree, "timealloc.factor", "50");
  Set(&tree, "timeopt.type", "single");  // one solve of the allocation, no min_scale
  const Pipeline fast = Pipeline::FromConfig(tree);
  const PlanResult f = fast.Plan(prepared, home.start, home.goal);
  ASSERT_EQ(f.status, Status::kInfeasible) << f.message;
  ASSERT_TRUE(fast.BuildFinalQp(f, &problem, &error)) << error;
  const std::unique_ptr<QpSolver> admm = QpSolverRegistry().Create("admm");
  EXPECT_EQ(admm->Solve(problem, QpSettings{}).status, Status::kInfeasible);

  // Every formulation exports through the same interface: min_snap's QP, solved again by
  // its config's backend (kkt), gives the plan's coefficients and cost.
  const Pipeline min_snap =
      Pipeline::FromFile(kSourceDir + "/configs/ablations/min_snap_waypoints.yaml");
  const PlanResult m = min_snap.Plan(prepared, home.start, home.goal);
  ASSERT_EQ(m.status, Status::kSuccess) << m.message;
  ASSERT_TRUE(min_snap.BuildFinalQp(m, &problem, &error)) << error;
  const QpSolution kkt = CreateQpSolver(min_snap.config().qp)->Solve(problem, min_snap.config().qp.settings);
  ASSERT_EQ(kkt.status, Status::kSuccess) << kkt.message;
  ASSERT_EQ(kkt.x.size(), m.qp.solution.x.size());
  EXPECT_LE((kkt.x - m.qp.solution.x).lpNorm<Eigen::Infinity>(),
            1e-12 * (1.0 + m.qp.solution.x.lpNorm<Eigen::Infinity>()));
  // Nothing to export from a plan that stopped before its QP.
  const PlanResult blocked = pipeline.Plan(prepared, home.start, Eigen::Vector2d(-5.0, -5.0));
  ASSERT_NE(blocked.status, Status::kSuccess);
  EXPECT_FALSE(pipeline.BuildFinalQp(blocked, &problem, &error));
  EXPECT_NE(error.find(blocked.failed_stage), std::string::npos) << error;
}

TEST(DensifyPath, ChainsLineOfSightSegmentsWithoutCuttingCorners) {
  GridMap map(40, 30, 0.1, Eigen::Vector2d(-1.0, 2.0));
  for (int y = 10; y < 20; ++y) map.Set({20, y}, Occupancy::kOccupied);
  const std::vector<Cell> vertices = {{2, 3}, {15, 8}, {25, 7}, {38, 27}, {10, 28}};
  std::vector<Cell> cells;
  std::string message;
  ASSERT_TRUE(DensifyPath(map, vertices, &cells, &message)) << message;
  EXPECT_EQ(cells.front(), vertices.front());
  EXPECT_EQ(cells.back(), vertices.back());
  std::size_t next_vertex = 1;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ASSERT_TRUE(map.IsFree(cells[i]));
    if (next_vertex < vertices.size() && cells[i] == vertices[next_vertex]) ++next_vertex;
    if (i == 0) continue;
    const int dx = cells[i].x - cells[i - 1].x, dy = cells[i].y - cells[i - 1].y;
    ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx || dy)) << i;
    if (dx && dy) {  // a diagonal step: both side cells free
      ASSERT_TRUE(map.IsFree(cells[i - 1].x + dx, cells[i - 1].y));
      ASSERT_TRUE(map.IsFree(cells[i - 1].x, cells[i - 1].y + dy));
    }
  }
  EXPECT_EQ(next_vertex, vertices.size()) << "every vertex is on the chain, in order";
  // Every chain cell touches its segment (centre within half a diagonal of it).
  auto distance_to_segments = [&](const Cell& c) {
    double best = INFINITY;
    for (std::size_t v = 1; v < vertices.size(); ++v) {
      const Eigen::Vector2d a(vertices[v - 1].x, vertices[v - 1].y);
      const Eigen::Vector2d b(vertices[v].x, vertices[v].y);
      const Eigen::Vector2d p(c.x, c.y);
      const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + s * (b - a) - p).norm());
    }
    return best;
  };
  for (const Cell& c : cells) EXPECT_LE(distance_to_segments(c), std::sqrt(0.5) + 1e-12);
  // A blocked segment is reported, naming it.
  EXPECT_FALSE(DensifyPath(map, {{15, 15}, {25, 15}}, &cells, &message));
  EXPECT_NE(message.find("segment 0"), std::string::npos) << message;
}

TEST(PlanJson, TrajectoryCsvPathAndCorridorDescribeThePlan) {
  const Home& home = TheHome();
  const Pipeline pipeline = Pipeline::FromFile(kPaper);
  const PlanResult r = pipeline.Plan(pipeline.Prepare(home.env.map), home.start, home.goal);
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;

  // Trajectory JSON: the coefficients and the control points reproduce the trajectory.
  const nlohmann::json tj = TrajectoryToJson(r.trajectory, &r.control_points);
  ASSERT_EQ(tj["num_segments"].get<int>(), r.trajectory.num_segments());
  std::vector<double> durations;
  std::vector<Eigen::MatrixXd> coefficients;
  for (const nlohmann::json& s : tj["segments"]) {
    durations.push_back(s["duration_s"].get<double>());
    const std::vector<double> x = s["coefficients"]["x"], y = s["coefficients"]["y"];
    const std::vector<double> px = s["control_points"]["x"], py = s["control_points"]["y"];
    Eigen::MatrixXd a(2, x.size()), p(2, px.size());
    for (std::size_t i = 0; i < x.size(); ++i) a.col(i) << x[i], y[i];
    for (std::size_t i = 0; i < px.size(); ++i) p.col(i) << px[i], py[i];
    coefficients.push_back(a);
    const BezierSegment bezier(p, durations.back());
    const int j = static_cast<int>(coefficients.size()) - 1;
    EXPECT_LE((bezier.Evaluate(0.3 * durations.back()) -
               r.trajectory.EvaluateSegment(j, 0.3 * durations.back()))
                  .norm(),
              1e-9);
  }
  const PolynomialTrajectory rebuilt(durations, coefficients);
  for (double f : {0.0, 0.17, 0.5, 0.93, 1.0}) {
    const double t = f * r.trajectory.total_duration();
    EXPECT_LE((rebuilt.Evaluate(t) - r.trajectory.Evaluate(t)).norm(), 1e-12);
  }

  // CSV: header, spacing, ends, and velocities that match finite differences of positions.
  std::ostringstream csv;
  ASSERT_TRUE(WriteTrajectoryCsv(r.trajectory, 0.05, csv));
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,x,y,vx,vy,ax,ay");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
    ASSERT_EQ(row.size(), 7u);
    rows.push_back(row);
  }
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows.front()[0], 0.0);
  EXPECT_NEAR(rows.back()[0], r.trajectory.total_duration(), 1e-9 * r.trajectory.total_duration());
  EXPECT_NEAR(rows.front()[1], r.start.x(), 1e-6);
  EXPECT_NEAR(rows.back()[2], r.goal.y(), 1e-6);
  for (std::size_t i = 1; i + 1 < rows.size(); ++i) {
    EXPECT_LE(rows[i + 1][0] - rows[i][0], 0.05 + 1e-12);
    const double dt = rows[i + 1][0] - rows[i - 1][0];
    EXPECT_NEAR((rows[i + 1][1] - rows[i - 1][1]) / dt, rows[i][3], 1e-3) << "row " << i;
  }
  EXPECT_FALSE(WriteTrajectoryCsv(r.trajectory, 0.0, csv));

  // Path and corridor JSON.
  const nlohmann::json path = PathToJson(r);
  EXPECT_EQ(path["search"]["type"], "astar");
  EXPECT_EQ(path["search"]["cells"].size(), r.search.cells.size());
  EXPECT_EQ(path["simplified"]["waypoints"].size(), r.simplified.waypoints.size());
  const nlohmann::json corridor = CorridorToJson(r);
  ASSERT_EQ(corridor["boxes"].size(), static_cast<std::size_t>(r.corridor.corridor.size()));
  EXPECT_EQ(corridor["waypoints"].size(), r.corridor.corridor.boxes.size() + 1);
  EXPECT_DOUBLE_EQ(corridor["boxes"][0]["min"][0].get<double>(),
                   r.corridor.corridor.boxes[0].min().x());

  // Result JSON: stable keys, one record per stage, flat form.
  const nlohmann::json j = PlanResultToJson(r);
  EXPECT_EQ(j["status"], "success");
  for (const std::string& stage : StageNames()) EXPECT_TRUE(j["stages"].contains(stage)) << stage;
  EXPECT_EQ(j["qp"]["backend"], "ipm");
  EXPECT_EQ(j["metrics"]["cost"].get<double>(), r.metrics.cost);
  EXPECT_EQ(j["verification"]["passed"], true);
  const nlohmann::json flat = FlattenJson(j);
  EXPECT_EQ(flat["stages.search.type"], "astar");
  // The time optimiser runs inside the formulation stage; the row names it (paper: min_scale).
  EXPECT_EQ(flat["timeopt.type"], "min_scale");
  EXPECT_EQ(flat["metrics.steep_turns"].get<int>(), r.metrics.steep_turns);
}

}  // namespace
}  // namespace trajlab

namespace trajlab {
namespace {

// The timeopt stage through a config: min_time's plan passes the full verification, is never
// slower than the ×1.5 retries of the same front end and backend, and min_scale's lies between.
TEST(PipelineTimeOptimisation, MinTimeIsVerifiedAndNoSlowerThanTheRetries) {
  const Home& home = TheHome();
  auto plan = [&](const std::string& timeopt) {
    ConfigValue tree = PaperTree();  // ipm at eps 1e-8
    Set(&tree, "timeopt.type", timeopt);
    const Pipeline pipeline = Pipeline::FromConfig(tree);
    return pipeline.Plan(pipeline.Prepare(home.env.map), home.start, home.goal);
  };
  const PlanResult retries = plan("scale_retry");
  const PlanResult scale = plan("min_scale");
  const PlanResult fastest = plan("min_time");
  for (const PlanResult* r : {&retries, &scale, &fastest}) {
    ASSERT_EQ(r->status, Status::kSuccess) << r->message;
    EXPECT_TRUE(r->verification_passed) << r->verification_failure;
  }
  EXPECT_LE(fastest.metrics.duration_s, scale.metrics.duration_s * (1.0 + 1e-12));
  EXPECT_LE(scale.metrics.duration_s, retries.metrics.duration_s * (1.0 + 1e-12));
  // Every row reports the same reference: the trapezoidal allocation at the robot's limits.
  EXPECT_DOUBLE_EQ(fastest.metrics.reference_duration_s, retries.metrics.reference_duration_s);
}

}  // namespace
}  // namespace trajlab
