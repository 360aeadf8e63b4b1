// Corridor generation and the bezier_corridor QP (build + solve) on a 200×200 home map
// (0.05 m cells, core/home_generator.h) with the paper's limits v_max = a_max = 0.25 (issue 5).
// Targets: corridor < 0.2 ms; QP with admm < 2 ms median for ~20 segments (ipm, trajlab's
// interior point, is timed on the same QPs for comparison).
//
// Argument: the home's obstacle count (seed 1): 24 gives a 7-box corridor, 49 a 20-box one
// (the "~20 segments"). The durations are the trapezoidal allocation on the junction
// centres, lengthened by the optimiser's time-scaling retry until the QP is feasible (found
// once with ipopt, outside the timed loop), so every timed solve is of the same feasible QP.
// Counters: segments, QP size, backend iterations, status (1 = success), cost.
#include <memory>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>

#include "core/home_generator.h"
#include "core/inflation.h"
#include "frontends/corridor/box_inflation.h"
#include "frontends/search/astar.h"
#include "solvers/formulation/bezier_corridor.h"
#include "solvers/formulation/corridor_trajectory_optimizer.h"
#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/ipopt_solver.h"
#include "timealloc/time_allocator_registry.h"

namespace trajlab {
namespace {

struct Scene {
  GridMap inflated;
  SearchResult path;
  Eigen::Vector2d start;
  Eigen::Vector2d goal;
  KinematicLimits limits;
};

Scene MakeScene(int obstacles) {
  HomeGeneratorOptions options;  // 10 m × 10 m at 0.05 m: 200 × 200 cells
  options.obstacle_count = obstacles;
  options.seed = 1;
  const HomeGeneratorResult home = GenerateHome(options);
  if (home.status != Status::kSuccess) throw std::runtime_error(home.message);
  const StartGoalResult query = PickStartGoalAcrossHome(home.home);
  if (query.status != Status::kSuccess) throw std::runtime_error(query.message);
  Scene s;
  s.inflated = InflateObstacles(home.home.map, 0.2);
  s.path = AStarSearch().Search(s.inflated, query.start_cell, query.goal_cell);
  if (s.path.status != Status::kSuccess) throw std::runtime_error(s.path.message);
  s.start = query.start;
  s.goal = query.goal;
  s.limits.v_max = 0.25;
  s.limits.a_max = 0.25;
  return s;
}

const Scene& TheScene(int obstacles) {
  static const Scene simple = MakeScene(24);
  static const Scene complex = MakeScene(49);
  return obstacles == 24 ? simple : complex;
}

void BM_BoxInflationCorridor(benchmark::State& state) {
  const Scene& scene = TheScene(static_cast<int>(state.range(0)));
  const BoxInflationCorridor generator;
  int boxes = 0;
  for (auto _ : state) {
    CorridorResult result = generator.Generate(scene.inflated, scene.path.cells);
    boxes = result.corridor.size();
    benchmark::DoNotOptimize(result);
  }
  state.counters["boxes"] = boxes;
  state.counters["path_cells"] = static_cast<double>(scene.path.cells.size());
}
BENCHMARK(BM_BoxInflationCorridor)->Arg(24)->Arg(49)->Unit(benchmark::kMicrosecond);

// The formulation's input at durations for which the QP is feasible (ipopt decides).
BezierCorridorInput FeasibleInput(int obstacles) {
  const Scene& scene = TheScene(obstacles);
  const CorridorResult corridor =
      BoxInflationCorridor().Generate(scene.inflated, scene.path.cells);
  if (corridor.status != Status::kSuccess) throw std::runtime_error(corridor.message);
  const AllocationResult allocation = TimeAllocatorRegistry().Create("trapezoidal")->Allocate(
      corridor.corridor.Waypoints(scene.start, scene.goal), scene.limits);
  if (allocation.status != Status::kSuccess) throw std::runtime_error(allocation.message);
  std::unique_ptr<QpSolver> ipopt = MakeIpoptSolver();
  CorridorTrajectoryOptimizerOptions options;
  options.time_scaling_retry.max_tries = 8;
  const CorridorTrajectoryResult result =
      CorridorTrajectoryOptimizer(*ipopt, QpSettings{}, options)
          .Optimize(corridor.corridor, scene.start, scene.goal, allocation.durations, scene.limits);
  BezierCorridorInput input = MakeBezierCorridorInput(
      corridor.corridor, scene.start, scene.goal, result.durations, scene.limits);
  return input;
}

void RunQp(benchmark::State& state, const QpSolver& solver) {
  const BezierCorridorInput input = FeasibleInput(static_cast<int>(state.range(0)));
  BezierCorridorFormulation formulation;
  QpProblem problem;
  QpSolution solution;
  std::string message;
  for (auto _ : state) {
    if (formulation.Build(input, &problem, &message) != Status::kSuccess) {
      state.SkipWithError(message.c_str());
      return;
    }
    solution = solver.Solve(problem, QpSettings{});
    benchmark::DoNotOptimize(solution);
  }
  state.counters["segments"] = input.num_segments();
  state.counters["variables"] = problem.num_variables();
  state.counters["rows"] = problem.num_constraints();
  state.counters["iterations"] = solution.iterations;
  state.counters["success"] = solution.status == Status::kSuccess ? 1 : 0;
  state.counters["cost"] = solution.objective * formulation.objective_scale();
  state.SetLabel(ToString(solution.status));
}

void BM_BezierQpAdmm(benchmark::State& state) { RunQp(state, AdmmSolver()); }
// With polishing (exact equality rows when the active set is right; see the tests).
void BM_BezierQpAdmmPolish(benchmark::State& state) {
  AdmmOptions options;
  options.polish = true;
  RunQp(state, AdmmSolver(options));
}
void BM_BezierQpIpopt(benchmark::State& state) {
  static const std::unique_ptr<QpSolver> ipopt = MakeIpoptSolver();
  RunQp(state, *ipopt);
}
// trajlab's interior point (solvers/qp/ipm_solver.h) on the same QPs.
void BM_BezierQpIpm(benchmark::State& state) { RunQp(state, IpmSolver()); }
BENCHMARK(BM_BezierQpAdmm)->Arg(24)->Arg(49)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BezierQpIpm)->Arg(24)->Arg(49)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BezierQpAdmmPolish)->Arg(24)->Arg(49)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BezierQpIpopt)->Arg(24)->Arg(49)->Unit(benchmark::kMillisecond);

void BM_BezierQpBuild(benchmark::State& state) {
  const BezierCorridorInput input = FeasibleInput(static_cast<int>(state.range(0)));
  BezierCorridorFormulation formulation;
  QpProblem problem;
  std::string message;
  for (auto _ : state) {
    formulation.Build(input, &problem, &message);
    benchmark::DoNotOptimize(problem);
  }
  state.counters["segments"] = input.num_segments();
}
BENCHMARK(BM_BezierQpBuild)->Arg(24)->Arg(49)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace trajlab

BENCHMARK_MAIN();
