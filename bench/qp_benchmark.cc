// Timings of the `admm` backend: every bundled Maros–Mészáros problem (eps 1e-6, polishing
// on, as in qp_test) and a minimum-snap QP with inequality rows, the size of the issue's
// target (100 segments, 2-D, degree 7: 1600 variables) solved to 1e-4: the project's
// bezier_corridor QP and a monomial min-snap stand-in with sampled box rows
// (MinSnapWithInequalitiesQp, bench/problems/qp_problem_set.h), and ipopt on the same two.
//
//   build/bench/qp_benchmark --benchmark_min_time=0.2
//
// Counters: iterations = ADMM iterations of the last solve, r_p / r_d = trajlab's residuals.
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench/problems/qp_problem_set.h"
#include "solvers/formulation/bezier_corridor.h"
#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/ipopt_solver.h"
#include "solvers/qp/qps_reader.h"

namespace trajlab {
namespace {

void ReportSolution(benchmark::State& state, const QpSolution& solution) {
  if (solution.status != Status::kSuccess) {
    state.SkipWithError((std::string("not solved: ") + ToString(solution.status) + " " +
                         solution.message)
                            .c_str());
    return;
  }
  state.counters["iterations"] = solution.iterations;
  state.counters["r_p"] = solution.residuals.primal;
  state.counters["r_d"] = solution.residuals.dual;
}

void BM_AdmmMarosMeszaros(benchmark::State& state, const std::string& name) {
  QpsModel model;
  std::string error;
  if (!ReadQpsFile(std::string(TRAJLAB_QPS_DIR) + "/" + name + ".QPS", {}, &model, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-6;
  settings.max_iter = 100000;
  AdmmOptions options;
  options.polish = true;
  const AdmmSolver solver(options);
  QpSolution solution;
  for (auto _ : state) {
    solution = solver.Solve(model.problem, settings);
    benchmark::DoNotOptimize(solution.x.data());
  }
  ReportSolution(state, solution);
}

// The project's own `bezier_corridor` formulation (paper §2.3) on a synthetic corridor: a
// seeded staircase of unit steps (+x or +y), box j = the bounding box of step j
// grown by 0.3 m, T_j = 8 s, v_max = a_max = 0.25 (the paper's robot), rest at both ends.
// 100 segments give the target size: 1600 variables.
bool BezierCorridorQp(int segments, QpProblem* problem, std::string* error) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> direction(0, 1);
  BezierCorridorInput input;
  Eigen::Vector2d point(0.0, 0.0);
  input.start = point;
  input.durations = Eigen::VectorXd::Constant(segments, 8.0);
  for (int j = 0; j < segments; ++j) {
    const Eigen::Vector2d steps[] = {{1.0, 0.0}, {0.0, 1.0}};
    const Eigen::Vector2d next = point + steps[direction(rng)];
    AxisAlignedBox box;
    box.min = point.cwiseMin(next) - Eigen::Vector2d::Constant(0.3);
    box.max = point.cwiseMax(next) + Eigen::Vector2d::Constant(0.3);
    input.boxes.push_back(box);
    point = next;
  }
  input.goal = point;
  input.limits.v_max = 0.25;
  input.limits.a_max = 0.25;
  BezierCorridorFormulation formulation;
  return formulation.Build(input, problem, error) == Status::kSuccess;
}

// admm at eps 1e-4 (the target tolerance); state.range(1) != 0 turns polishing on.
void SolveWithAdmm(benchmark::State& state, const QpProblem& problem) {
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-4;
  settings.max_iter = 100000;
  AdmmOptions options;
  options.polish = state.range(1) != 0;
  const AdmmSolver solver(options);
  QpSolution solution;
  for (auto _ : state) {
    solution = solver.Solve(problem, settings);
    benchmark::DoNotOptimize(solution.x.data());
  }
  state.counters["n"] = problem.num_variables();
  state.counters["m"] = problem.num_constraints();
  ReportSolution(state, solution);
}

void BM_AdmmBezierCorridor(benchmark::State& state) {
  QpProblem problem;
  std::string error;
  if (!BezierCorridorQp(static_cast<int>(state.range(0)), &problem, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  SolveWithAdmm(state, problem);
}

void BM_AdmmMinSnapCorridor(benchmark::State& state) {
  const QpProblem problem = MinSnapWithInequalitiesQp(static_cast<int>(state.range(0)));
  SolveWithAdmm(state, problem);
}

// Another backend on the same two 100-segment QPs at the same tolerance: ipopt (the issue's
// "≥ 10× faster") and ipm, trajlab's interior point.
void SolveTrajectoryQpWith(benchmark::State& state, const QpSolver& solver) {
  QpProblem problem;
  std::string error;
  if (state.range(0) == 0) {
    if (!BezierCorridorQp(100, &problem, &error)) {
      state.SkipWithError(error.c_str());
      return;
    }
  } else {
    problem = MinSnapWithInequalitiesQp(100);
  }
  QpSettings settings;
  settings.eps_abs = settings.eps_rel = 1e-4;
  QpSolution solution;
  for (auto _ : state) {
    solution = solver.Solve(problem, settings);
    benchmark::DoNotOptimize(solution.x.data());
  }
  ReportSolution(state, solution);
}

void BM_IpoptOnTrajectoryQp(benchmark::State& state) {
  SolveTrajectoryQpWith(state, *MakeIpoptSolver());
}
void BM_IpmOnTrajectoryQp(benchmark::State& state) { SolveTrajectoryQpWith(state, IpmSolver()); }

BENCHMARK_CAPTURE(BM_AdmmMarosMeszaros, GENHS28, std::string("GENHS28"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AdmmMarosMeszaros, HS21, std::string("HS21"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AdmmMarosMeszaros, HS35, std::string("HS35"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AdmmMarosMeszaros, HS51, std::string("HS51"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AdmmMarosMeszaros, HS76, std::string("HS76"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AdmmMarosMeszaros, QAFIRO, std::string("QAFIRO"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AdmmMarosMeszaros, QPTEST, std::string("QPTEST"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AdmmMarosMeszaros, TAME, std::string("TAME"))->Unit(benchmark::kMicrosecond);
// Args: {segments, polish}; polish is off by default.
BENCHMARK(BM_AdmmBezierCorridor)->Args({100, 0})->Args({100, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AdmmMinSnapCorridor)
    ->Args({100, 0})
    ->Args({100, 1})
    ->Unit(benchmark::kMicrosecond);
// Arg: 0 = the bezier_corridor QP, 1 = the min-snap stand-in.
BENCHMARK(BM_IpoptOnTrajectoryQp)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IpmOnTrajectoryQp)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace trajlab

BENCHMARK_MAIN();
