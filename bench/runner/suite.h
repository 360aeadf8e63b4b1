// A benchmark suite (docs/benchmarks.md): which maps, which queries on them, which pipeline
// variants, how many repeats. Read from YAML through core/config, so every error names the
// file, line and key (unknown keys list the allowed ones, values out of range give the
// range, and the variants' pipeline configs are validated completely before anything runs).
//
//   name: small
//   repeats: 1
//   maps:
//     - {name: home24, generator: {obstacle_count: 24}, seeds: [1, 2]}
//     - {file: ../../tests/data/rosmaps/turtlebot3_world/map.yaml}
//   queries: {random: {count: 3, seed: 1, min_distance: 3.0}}
//   variants:
//     - {config: ../paper.yaml}
//     - {config: ../paper.yaml, name: fast, set: {robot.v_max: 0.5}}
//   axes:
//     base: ../paper.yaml
//     values: {timealloc.type: [trapezoidal, uniform], qp.type: [admm, ipopt]}
//
// Paths are relative to the suite file. A generated map with n seeds is n maps
// (`home24_s1`, `home24_s2`); an axes block makes one variant per element of the cartesian
// product of its value lists, named `<base>+<key>=<value>+…` (a trailing `.type` dropped).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/config/config_value.h"
#include "core/grid_map.h"
#include "core/home_generator.h"
#include "bench/pipeline/pipeline_config.h"

namespace trajlab {

// How the queries of a map are made; the kinds are concatenated in this order.
struct SuiteQueries {
  struct Pair {
    Eigen::Vector2d start = Eigen::Vector2d::Zero();  // world metres
    Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  };
  std::vector<Pair> pairs;   // `pairs: [{start: [x, y], goal: [x, y]}, …]`
  bool across_home = false;  // generated maps: PickStartGoalAcrossHome (first to last room)
  int random_count = 0;      // `random: {count, seed, min_distance, radius}`
  std::uint64_t random_seed = 1;
  double random_min_distance_m = 1.0;  // straight-line distance between start and goal, m
  // Inflation radius of the map the random queries are drawn from, m; negative = the
  // largest robot.radius of the suite's variants (so the queries are valid for all of them).
  double random_radius_m = -1.0;

  int count() const {
    return static_cast<int>(pairs.size()) + (across_home ? 1 : 0) + random_count;
  }
};

struct SuiteMap {
  std::string name;        // unique in the suite, no '/'
  std::string file;        // map file (resolved against the suite's folder); "" = generated
  bool generated = false;
  HomeGeneratorOptions generator;  // the seed included
  SuiteQueries queries;    // the suite's, or the map entry's own `queries`
  ConfigLocation where;    // of the map entry, for error messages
};

struct SuiteVariant {
  std::string name;         // unique in the suite, no '/'
  std::string config_file;  // the pipeline config it starts from (resolved)
  std::string overrides;    // flow text of the overrides applied on top ("" for none)
  PipelineConfig config;    // merged and validated
};

struct Suite {
  std::string name;
  std::string source;  // the suite file
  int repeats = 1;
  std::vector<SuiteMap> maps;
  std::vector<SuiteVariant> variants;
};

// Parses and validates a suite (throws ConfigError with file:line). `base_dir` is where
// relative paths start (the suite file's folder).
Suite ReadSuite(const ConfigValue& root, const std::string& base_dir);
// LoadConfigFile + ReadSuite.
Suite LoadSuite(const std::string& path);

// The map of a suite entry: read from its file (unknown cells kept, for each variant's
// map.unknown to decide) or generated. `home` receives the generated environment (rooms,
// for across_home queries); it is left empty for map files. False with a message when the
// file cannot be read or the generator fails.
bool BuildSuiteMap(const SuiteMap& entry, GridMap* map, HomeEnvironment* home,
                   std::string* message);

}  // namespace trajlab
