// Google Benchmark: time per query and expansions per second of the path searches on the
// MovingAI maps maze512-1-0 and random512-10-0 (issue 2 targets: A* >= 10 M expansions/s,
// JPS >= 5x faster than A* per query on random512-10-0).
//
// Each benchmark runs a fixed set of scenarios per iteration: the last buckets of the
// .scen file (the longest queries), one search instance reused across queries as a planner
// would. Counters: query_time (seconds per query), expansions/s, expansions/query.
// BM_JpsFirstQuery measures what the first query on a new map pays once (padded grid copy,
// jump bit tables, and the pages of the node table that the query touches).
//
//   search_benchmark --benchmark_min_time=0.5
#include <cstdio>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/map_io/movingai_map.h"
#include "frontends/search/search_registry.h"

namespace trajlab {
namespace {

struct Scenarios {
  GridMap map;
  std::vector<MovingAiScenario> queries;  // the benchmark's fixed query set
  bool ok = false;
};

// The last `buckets` buckets of the scenario file.
Scenarios Load(const std::string& name, int buckets) {
  const std::string dir = std::string(TRAJLAB_BENCH_DATA_DIR) + "/movingai/";
  Scenarios s;
  ReadResult<GridMap> map = ReadMovingAiMap(dir + name + ".map");
  ReadResult<std::vector<MovingAiScenario>> scen = ReadMovingAiScenarios(dir + name + ".map.scen");
  if (!map.ok() || !scen.ok()) {
    std::fprintf(stderr, "search_benchmark: %s\n", (map.ok() ? scen.message : map.message).c_str());
    return s;
  }
  s.map = std::move(map.value);
  const int last = scen.value.back().bucket;
  for (const MovingAiScenario& q : scen.value) {
    if (q.bucket > last - buckets) s.queries.push_back(q);
  }
  s.ok = true;
  return s;
}

void BM_Search(benchmark::State& state, const Scenarios* s, const std::string& algorithm) {
  if (!s->ok) {
    state.SkipWithError("MovingAI data not found");
    return;
  }
  auto search = PathSearchRegistry().Create(algorithm);
  search->Search(s->map, s->queries.front().start, s->queries.front().goal);  // warm caches
  std::size_t expansions = 0;
  std::size_t failures = 0;
  for (auto _ : state) {
    for (const MovingAiScenario& q : s->queries) {
      const SearchResult r = search->Search(s->map, q.start, q.goal);
      expansions += r.expansions;
      failures += r.status != Status::kSuccess;
      benchmark::DoNotOptimize(r.length);
    }
  }
  if (failures > 0) state.SkipWithError("a query failed");
  const double queries = static_cast<double>(s->queries.size());
  state.counters["queries"] = queries;
  state.counters["query_time"] = benchmark::Counter(
      queries, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["expansions/s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["expansions/query"] = benchmark::Counter(
      static_cast<double>(expansions) / queries, benchmark::Counter::kAvgIterations);
}

void BM_JpsFirstQuery(benchmark::State& state, const Scenarios* s) {
  if (!s->ok) {
    state.SkipWithError("MovingAI data not found");
    return;
  }
  const MovingAiScenario& q = s->queries.front();
  for (auto _ : state) {
    auto search = PathSearchRegistry().Create("jps");  // new instance: nothing cached
    benchmark::DoNotOptimize(search->Search(s->map, q.start, q.goal).length);
  }
}

}  // namespace
}  // namespace trajlab

int main(int argc, char** argv) {
  using trajlab::Scenarios;
  static const Scenarios maze = trajlab::Load("maze512-1-0", 5);        // 50 queries
  static const Scenarios random = trajlab::Load("random512-10-0", 10);  // 100 queries
  for (const auto& [name, data] : {std::pair<const char*, const Scenarios*>{"maze512-1-0", &maze},
                                   {"random512-10-0", &random}}) {
    for (const char* algorithm : {"astar", "jps", "theta_star", "dijkstra"}) {
      benchmark::RegisterBenchmark((std::string("search/") + algorithm + "/" + name).c_str(),
                                   trajlab::BM_Search, data, std::string(algorithm))
          ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark((std::string("jps_first_query/") + name).c_str(),
                                 trajlab::BM_JpsFirstQuery, data)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
