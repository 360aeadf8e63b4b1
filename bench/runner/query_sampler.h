// The queries of one suite map: explicit pairs, the across-home query of a generated map,
// and random pairs drawn from the free space of the inflated map, reachable from each other.
//
// Random draws are deterministic on every machine: SplitMix64 seeded from the suite's seed
// and the map's name (FNV-1a), integer draws over the list of free cells, cell centres as
// points. A pair is accepted when both cells are free on the map (unknown cells resolved as
// occupied) inflated by `random_radius_m`, lie in the same 4-connected free region (the
// cells 8-connected moves without corner cutting reach) and are at least
// `random_min_distance_m` apart.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bench/runner/suite.h"
#include "core/grid_map.h"
#include "core/home_generator.h"

namespace trajlab {

struct SuiteQuery {
  int index = 0;          // position in the map's query list
  std::string kind;       // "pair", "across_home" or "random"
  std::int64_t seed = -1;  // "random": the suite's random.seed (mixed with the map name), else -1
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // world metres
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
};

// The queries of `entry` on `map` (`home` for across_home). False with a message when a
// kind cannot be produced (no across-home pair; not enough reachable pairs after
// 10000 draws per query).
bool MakeSuiteQueries(const SuiteMap& entry, const GridMap& map, const HomeEnvironment& home,
                      std::vector<SuiteQuery>* queries, std::string* message);

// The seed of the random draw on a map: `seed` mixed with FNV-1a of the map's name.
std::uint64_t QuerySeed(std::uint64_t seed, const std::string& map_name);

}  // namespace trajlab
