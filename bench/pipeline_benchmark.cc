// The whole paper pipeline (configs/paper.yaml: A*, box corridor, trapezoidal, Bezier minimum
// snap, admm) on the generated complex home (10 m × 10 m at 0.05 m, 49 obstacles, seed 1),
// per stage and end to end, and the sweep runner's throughput with --jobs 1 and 2 (issue 7).
// Targets: end to end < 5 ms median with admm; --jobs 2 ≥ 1.7× the runs/s of --jobs 1 on a
// 200-run suite.
//
//   BM_Prepare            resolve + distance field + inflation of the map (once per map)
//   BM_Plan/<query>       Plan() with a PlanWorkspace: query 0 is the across-home query,
//                         1..10 random reachable queries ≥ 3 m apart (bench/runner/
//                         query_sampler.h). Counters: each stage's mean time (ms), status
//                         (1 = success), segments, QP iterations.
//   BM_PlanAdmm/<query>   the same with the admm ablation (configs/ablations/qp_admm.yaml).
//   BM_Sweep/jobs:N       RunSweep of 200 runs (the paper config, 100 random queries on each
//                         of two complex homes), rows written to a temporary folder.
//                         Counter runs_per_s; real time.
//
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true for medians.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench/runner/query_sampler.h"
#include "bench/runner/suite.h"
#include "bench/runner/sweep_runner.h"
#include "bench/pipeline/pipeline.h"

namespace trajlab {
namespace {

const std::string kSourceDir = TRAJLAB_SOURCE_DIR;

struct Scene {
  Pipeline pipeline = Pipeline::FromFile(kSourceDir + "/configs/paper.yaml");
  GridMap map;
  PreparedMap prepared;
  std::vector<SuiteQuery> queries;
};

const Scene& TheScene() {
  static const Scene scene = [] {
    Scene s;
    SuiteMap entry;
    entry.name = "complex_home";
    entry.generated = true;
    entry.generator.obstacle_count = 49;  // 10 m × 10 m at 0.05 m by default
    entry.generator.seed = 1;
    entry.queries.across_home = true;
    entry.queries.random_count = 10;
    entry.queries.random_seed = 2026;
    entry.queries.random_min_distance_m = 3.0;
    entry.queries.random_radius_m = 0.2;
    HomeEnvironment home;
    std::string message;
    if (!BuildSuiteMap(entry, &s.map, &home, &message) ||
        !MakeSuiteQueries(entry, s.map, home, &s.queries, &message)) {
      throw std::runtime_error(message);
    }
    s.prepared = s.pipeline.Prepare(s.map);
    return s;
  }();
  return scene;
}

void BM_Prepare(benchmark::State& state) {
  const Scene& s = TheScene();
  for (auto _ : state) {
    PreparedMap prepared = s.pipeline.Prepare(s.map);
    benchmark::DoNotOptimize(prepared.inflated.cells().data());
  }
}
BENCHMARK(BM_Prepare)->Unit(benchmark::kMillisecond);

void PlanWith(benchmark::State& state, const Pipeline& pipeline) {
  const Scene& s = TheScene();
  const SuiteQuery& q = s.queries.at(static_cast<std::size_t>(state.range(0)));
  PlanWorkspace workspace;
  std::map<std::string, double> stage_time;
  PlanResult last;
  for (auto _ : state) {
    last = pipeline.Plan(s.prepared, q.start, q.goal, &workspace);
    for (const StageRecord& r : last.stages) stage_time[r.stage] += r.time_s;
    benchmark::DoNotOptimize(last.metrics.cost);
  }
  const double n = static_cast<double>(state.iterations());
  for (const auto& [stage, total] : stage_time) {
    if (stage != "input") state.counters[stage + "_ms"] = 1e3 * total / n;
  }
  state.counters["success"] = last.status == Status::kSuccess ? 1 : 0;
  state.counters["segments"] = last.metrics.segments;
  state.counters["qp_iterations"] = last.qp.solution.iterations;
  state.SetLabel(q.kind + (last.status == Status::kSuccess ? "" : " " + last.failed_stage + ": " +
                                                                     ToString(last.status)));
}
void BM_Plan(benchmark::State& state) { PlanWith(state, TheScene().pipeline); }
// The same with the `admm` ablation (configs/ablations/qp_admm.yaml; the map preparation does
// not depend on the QP backend, so the scene's prepared map serves both).
void BM_PlanAdmm(benchmark::State& state) {
  static const Pipeline admm = Pipeline::FromFile(kSourceDir + "/configs/ablations/qp_admm.yaml");
  PlanWith(state, admm);
}
BENCHMARK(BM_Plan)->DenseRange(0, 10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanAdmm)->DenseRange(0, 10)->Unit(benchmark::kMillisecond);

void BM_Sweep(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("trajlab_pipeline_benchmark_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream suite(dir / "suite.yaml");
    suite << "name: throughput\n"
             "maps:\n"
             "  - {name: complex_home, generator: {obstacle_count: 49}, seeds: [1, 2]}\n"
             "queries: {random: {count: 100, seed: 7, min_distance: 3.0}}\n"
             "variants: [{config: " << kSourceDir << "/configs/paper.yaml}]\n";
  }
  const Suite suite = LoadSuite((dir / "suite.yaml").string());
  int runs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir / "out");
    state.ResumeTiming();
    SweepOptions options;
    options.out_dir = (dir / "out").string();
    options.jobs = jobs;
    options.show_progress = false;
    std::ostringstream log;
    const SweepResult result = RunSweep(suite, options, log);
    if (result.status != Status::kSuccess) {
      state.SkipWithError(result.message.c_str());
      break;
    }
    runs += result.ran;
  }
  state.counters["runs"] = benchmark::Counter(runs / static_cast<double>(state.iterations()));
  state.counters["runs_per_s"] = benchmark::Counter(runs, benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_Sweep)->ArgName("jobs")->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace trajlab

BENCHMARK_MAIN();
