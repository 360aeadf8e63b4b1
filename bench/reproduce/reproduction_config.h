// What `trajlab reproduce paper` runs (configs/paper/reproduction.yaml, docs/reproduction.md):
// the generated stand-ins of the paper's two environments, the paper's planner and its two
// variants (uniform time allocation, §2.2 minimum snap through the waypoints), and the few
// settings of the output and of the claims.
//
//   environments: [simple_home.yaml, complex_home.yaml]   # each: name, title, home, query, paper
//   planner: planner.yaml
//   uniform: uniform_timealloc.yaml
//   min_snap: min_snap_waypoints.yaml
//   output: {trajectory_spacing: 0.05, profile_samples: 201}
//   claims: {corridor_exit_tolerance: 0.05, duration_timeopts: [scale_retry, min_time]}
//
// Paths are relative to the file that names them; every file may `include:` others.
// Unknown keys and out-of-range values are ConfigErrors naming file and line.
#pragma once

#include <string>
#include <vector>

#include "core/home_generator.h"
#include "bench/pipeline/pipeline_config.h"

namespace trajlab {

// One environment file (configs/paper/simple_home.yaml).
struct PaperEnvironmentConfig {
  std::string source;  // the file
  std::string name;    // "simple": names the data directory and the figure files
  std::string title;   // for figure titles and the claims table
  HomeGeneratorOptions home;  // `home`: width, height, resolution, rooms_x, rooms_y, obstacles, seed, ...
  StartGoalOptions query;     // `query`: clearance
  // `paper`: what the paper reports for this environment (-1 = not reported).
  int paper_figure = -1;
  int paper_steep_turns = -1;   // "the path planned by A* has 7 steep path turns"
  int paper_smooth_turns = -1;  // "the optimized path has only 2 smooth turns"
};

// Claim (6b) under another time optimiser: the planner and the uniform variant with their
// `timeopt` section replaced by {type: timeopt} (that optimiser's defaults).
struct TimingVariant {
  std::string timeopt;       // a TimeOptimizerRegistry() name
  PipelineConfig trapezoidal;  // the planner with this optimiser
  PipelineConfig uniform;      // the uniform variant with this optimiser
};

struct ReproductionConfig {
  std::string source;
  std::vector<PaperEnvironmentConfig> environments;
  PipelineConfig planner;   // the paper's pipeline (trapezoidal, bezier_corridor)
  PipelineConfig uniform;   // the same with uniform time allocation (Fig. 3a)
  PipelineConfig min_snap;  // §2.2: min_snap through the waypoints, no corridor
  double trajectory_spacing_s = 0.05;  // s between rows of the trajectory CSVs, > 0
  int profile_samples = 201;           // samples of a continuous velocity profile, ≥ 2
  double corridor_exit_tolerance_m = 0.05;  // claim 5: "leaves the corridor" beyond this, m
  // `claims.duration_timeopts`: claim (6b) is also evaluated under each of these (the
  // planner's own time optimiser is always evaluated); none by default.
  std::vector<TimingVariant> duration_variants;
};

// Throws ConfigError (file:line) for unreadable files, unknown keys, bad values, an empty
// environment list, duplicate environment names.
PaperEnvironmentConfig LoadPaperEnvironmentConfig(const std::string& path);
ReproductionConfig LoadReproductionConfig(const std::string& path);

}  // namespace trajlab
