#include "bench/runner/query_sampler.h"

#include <cstdio>

#include "bench/runner/text_hash.h"
#include "core/inflation.h"
#include "core/split_mix64.h"

namespace trajlab {
namespace {

void AddQuery(const char* kind, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
              std::int64_t seed, std::vector<SuiteQuery>* queries) {
  SuiteQuery query;
  query.index = static_cast<int>(queries->size());
  query.kind = kind;
  query.seed = seed;
  query.start = start;
  query.goal = goal;
  queries->push_back(query);
}

// Labels the 4-connected free regions of `map` (-1 for blocked cells).
std::vector<int> LabelRegions(const GridMap& map) {
  std::vector<int> label(map.size(), -1);
  std::vector<Cell> stack;
  int next = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (label[i] >= 0 || map.cells()[i] != Occupancy::kFree) continue;
    stack.push_back(map.CellOf(i));
    label[i] = next;
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      const Cell neighbours[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
      for (const Cell& n : neighbours) {
        if (!map.IsFree(n) || label[map.Index(n)] >= 0) continue;
        label[map.Index(n)] = next;
        stack.push_back(n);
      }
    }
    ++next;
  }
  return label;
}

bool DrawRandom(const SuiteMap& entry, const GridMap& map, std::vector<SuiteQuery>* queries,
                std::string* message) {
  const SuiteQueries& q = entry.queries;
  const GridMap inflated =
      InflateObstacles(map.ResolveUnknown(UnknownPolicy::kOccupied), q.random_radius_m);
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < inflated.size(); ++i) {
    if (inflated.cells()[i] == Occupancy::kFree) free.push_back(i);
  }
  if (free.size() < 2) {
    *message = "map '" + entry.name + "': fewer than two free cells after inflation";
    return false;
  }
  const std::vector<int> region = LabelRegions(inflated);
  SplitMix64 rng(QuerySeed(q.random_seed, entry.name));
  const double min_squared = q.random_min_distance_m * q.random_min_distance_m;
  constexpr int kDrawsPerQuery = 10000;
  const auto last = static_cast<std::int64_t>(free.size()) - 1;
  for (int k = 0; k < q.random_count; ++k) {
    bool found = false;
    for (int draw = 0; draw < kDrawsPerQuery && !found; ++draw) {
      const std::size_t a = free[static_cast<std::size_t>(rng.UniformInt(0, last))];
      const std::size_t b = free[static_cast<std::size_t>(rng.UniformInt(0, last))];
      if (a == b || region[a] != region[b]) continue;
      const Eigen::Vector2d start = inflated.CellCenter(inflated.CellOf(a));
      const Eigen::Vector2d goal = inflated.CellCenter(inflated.CellOf(b));
      if ((goal - start).squaredNorm() < min_squared) continue;
      AddQuery("random", start, goal, static_cast<std::int64_t>(q.random_seed), queries);
      found = true;
    }
    if (!found) {
      char text[200];
      std::snprintf(text, sizeof(text),
                    "map '%s': no reachable pair at least %.6g m apart in %d draws (query %d)",
                    entry.name.c_str(), q.random_min_distance_m, kDrawsPerQuery, k);
      *message = text;
      return false;
    }
  }
  return true;
}

}  // namespace

std::uint64_t QuerySeed(std::uint64_t seed, const std::string& map_name) {
  return seed ^ Fnv1a64(map_name);
}

bool MakeSuiteQueries(const SuiteMap& entry, const GridMap& map, const HomeEnvironment& home,
                      std::vector<SuiteQuery>* queries, std::string* message) {
  queries->clear();
  for (const SuiteQueries::Pair& pair : entry.queries.pairs) {
    AddQuery("pair", pair.start, pair.goal, -1, queries);
  }
  if (entry.queries.across_home) {
    StartGoalOptions options;
    options.clearance_m = entry.queries.random_radius_m;
    const StartGoalResult picked = PickStartGoalAcrossHome(home, options);
    if (picked.status != Status::kSuccess) {
      *message = "map '" + entry.name + "': across_home: " + picked.message;
      return false;
    }
    AddQuery("across_home", picked.start, picked.goal, -1, queries);
  }
  if (entry.queries.random_count > 0) return DrawRandom(entry, map, queries, message);
  return true;
}

}  // namespace trajlab
