// Minimum-snap generation through waypoints (issue 3): build and solve a 2-D min_snap problem
// (k = 4, n = 7) of 10, 100 and 1000 segments with the `kkt` QP backend and with the banded
// fast path, each split into build, solve and total. Complexity() fits the growth in h.
//
//   min_snap_benchmark --benchmark_min_time=0.2
#include <random>

#include <benchmark/benchmark.h>

#include "solvers/formulation/min_snap.h"
#include "solvers/formulation/min_snap_banded.h"
#include "solvers/qp/kkt_solver.h"

namespace trajlab {
namespace {

// Random 2-D waypoints in a 10 m square, durations uniform in [0.5, 1.5] s (seeded).
MinSnapInput Problem(int segments) {
  std::mt19937 rng(12345u + static_cast<unsigned>(segments));
  std::uniform_real_distribution<double> position(0.0, 10.0);
  std::uniform_real_distribution<double> duration(0.5, 1.5);
  MinSnapInput input;
  input.waypoints.resize(2, segments + 1);
  for (int c = 0; c <= segments; ++c) {
    input.waypoints(0, c) = position(rng);
    input.waypoints(1, c) = position(rng);
  }
  input.durations.resize(segments);
  for (int j = 0; j < segments; ++j) input.durations[j] = duration(rng);
  return input;
}

void RequireSuccess(benchmark::State& state, Status status, const std::string& message) {
  if (status != Status::kSuccess) state.SkipWithError(message.c_str());
}

void BM_KktBuild(benchmark::State& state) {
  const MinSnapInput input = Problem(static_cast<int>(state.range(0)));
  QpProblem qp;
  std::string message;
  for (auto _ : state) {
    const Status status = BuildMinSnapQp(input, &qp, &message);
    benchmark::DoNotOptimize(qp.A.nonZeros());
    if (status != Status::kSuccess) {
      state.SkipWithError(message.c_str());
      break;
    }
  }
  state.SetComplexityN(state.range(0));
}

void BM_KktSolve(benchmark::State& state) {
  const MinSnapInput input = Problem(static_cast<int>(state.range(0)));
  QpProblem qp;
  std::string message;
  RequireSuccess(state, BuildMinSnapQp(input, &qp, &message), message);
  const KktSolver solver;
  for (auto _ : state) {
    const QpSolution solution = solver.Solve(qp, QpSettings{});
    benchmark::DoNotOptimize(solution.x.data());
    if (solution.status != Status::kSuccess) {
      state.SkipWithError(solution.message.c_str());
      break;
    }
    state.counters["refinement_steps"] = solution.iterations;
  }
  state.SetComplexityN(state.range(0));
}

void BM_KktTotal(benchmark::State& state) {
  const MinSnapInput input = Problem(static_cast<int>(state.range(0)));
  const KktSolver solver;
  for (auto _ : state) {
    const MinSnapSolution solution = SolveMinSnap(input, solver);
    benchmark::DoNotOptimize(solution.cost);
    if (solution.status != Status::kSuccess) {
      state.SkipWithError(solution.message.c_str());
      break;
    }
  }
  state.SetComplexityN(state.range(0));
}

void BM_BandedBuild(benchmark::State& state) {  // rows, band storage and LU (durations only)
  const MinSnapInput input = Problem(static_cast<int>(state.range(0)));
  BandedMinSnapSolver solver;
  std::string message;
  for (auto _ : state) {
    const Status status = solver.Factorize(input, &message);
    if (status != Status::kSuccess) {
      state.SkipWithError(message.c_str());
      break;
    }
  }
  state.SetComplexityN(state.range(0));
}

void BM_BandedSolve(benchmark::State& state) {  // both axes, refinement, trajectory output
  const MinSnapInput input = Problem(static_cast<int>(state.range(0)));
  BandedMinSnapSolver solver;
  std::string message;
  RequireSuccess(state, solver.Factorize(input, &message), message);
  PolynomialTrajectory trajectory;
  for (auto _ : state) {
    const Status status = solver.Solve(input, &trajectory, &message);
    benchmark::DoNotOptimize(trajectory.num_segments());
    if (status != Status::kSuccess) {
      state.SkipWithError(message.c_str());
      break;
    }
  }
  state.SetComplexityN(state.range(0));
}

void BM_BandedTotal(benchmark::State& state) {
  const MinSnapInput input = Problem(static_cast<int>(state.range(0)));
  PolynomialTrajectory trajectory;
  std::string message;
  for (auto _ : state) {
    const Status status = SolveMinSnapBanded(input, &trajectory, &message);
    benchmark::DoNotOptimize(trajectory.num_segments());
    if (status != Status::kSuccess) {
      state.SkipWithError(message.c_str());
      break;
    }
  }
  state.SetComplexityN(state.range(0));
}

BENCHMARK(BM_KktBuild)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_KktSolve)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_KktTotal)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_BandedBuild)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_BandedSolve)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_BandedTotal)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);

}  // namespace
}  // namespace trajlab

BENCHMARK_MAIN();
