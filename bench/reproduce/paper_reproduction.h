// The runs behind the paper's figures and the evaluation of its claims (issue 8,
// docs/reproduction.md). For each environment of a ReproductionConfig:
//
//   generate the home (core/home_generator.h), pick start and goal across it,
//   Prepare the map once, then Plan with
//     planner   the paper's pipeline (trapezoidal time, Bezier corridor)   Figs. 2, 4, 5
//     uniform   the same with uniform time allocation                       Fig. 3
//     min_snap  §2.2: minimum snap through the A* waypoints                 overshoot figure
//   and measure the §2.2 trajectory against the map and the planner's corridor (excursion).
//
// The claims (1)-(6) of issue 8 are then evaluated per environment from these results with the
// definitions of docs/metrics.md; each ClaimCheck carries its numbers and pass/fail, and a
// failed claim is a finding, not an error.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "bench/reproduce/reproduction_config.h"
#include "core/home_generator.h"
#include "bench/pipeline/pipeline.h"
#include "core/status.h"

namespace trajlab {

// A maximal time interval during which a sampled condition holds (a collision, a corridor exit).
struct TimeInterval {
  double begin_s = 0.0;
  double end_s = 0.0;
  double worst = 0.0;                              // deepest clearance / largest exit, m
  Eigen::Vector2d worst_point = Eigen::Vector2d::Zero();
};

// The §2.2 trajectory against the original map and the planner's corridor, on samples no more
// than `spacing_s` apart (ends included).
struct Excursion {
  int samples = 0;
  double spacing_s = 0.0;
  double min_clearance_m = 0.0;     // signed, on the original map's field (< 0: collision)
  Eigen::Vector2d min_clearance_point = Eigen::Vector2d::Zero();
  double max_outside_corridor_m = 0.0;  // Euclidean distance outside the union of the boxes
  Eigen::Vector2d max_outside_point = Eigen::Vector2d::Zero();
  int colliding_samples = 0;        // clearance < 0
  int contact_samples = 0;          // clearance < robot radius: the robot's disc hits something
  int outside_samples = 0;          // outside the union by more than the exit tolerance
  std::vector<TimeInterval> collisions;      // clearance < 0
  std::vector<TimeInterval> corridor_exits;  // outside by more than the tolerance
};

// Samples `trajectory` and measures it against `prepared`'s field and `boxes` (their union).
Excursion MeasureExcursion(const PolynomialTrajectory& trajectory, const PreparedMap& prepared,
                           const std::vector<Eigen::AlignedBox2d>& boxes, double robot_radius_m,
                           double exit_tolerance_m, double spacing_s = 1e-3);

// The planner and the uniform variant under one of claims.duration_timeopts.
struct TimingRun {
  std::string timeopt;
  PlanResult trapezoidal;
  PlanResult uniform;
};

struct EnvironmentRun {
  PaperEnvironmentConfig config;
  HomeGeneratorResult generated;
  StartGoalResult query;
  PreparedMap prepared;  // of the planner (all three configs share map and robot sections)
  PlanResult planner;
  PlanResult uniform;
  PlanResult min_snap;
  std::vector<TimingRun> timing;  // one per config.duration_variants, in that order
  Excursion min_snap_excursion;  // against the planner's corridor
  Excursion bezier_excursion;    // the planner's trajectory, same measure (for the figure)
  int dense_path_turns = -1;     // heading changes ≥ turn_angle along the raw A* cell chain
  Status status = Status::kSolverError;  // success when every run produced a trajectory
  std::string message;
};

struct ClaimCheck {
  int number = 0;              // 1..6 (issue 8)
  std::string label;           // "1".."5", "6a" (snap energy), "6b" (duration)
  std::string environment;     // its name
  std::string statement;       // what the paper claims
  std::string paper;           // what the paper reports ("" when it gives no number)
  std::string metric;          // how trajlab measures it (docs/metrics.md)
  std::string measured;        // the numbers, one line
  nlohmann::json values;       // the same numbers, by name
  bool pass = false;
};

struct PaperReproduction {
  ReproductionConfig config;
  std::vector<EnvironmentRun> runs;
  std::vector<ClaimCheck> claims;  // per claim number, then per environment
  Status status = Status::kSolverError;  // success when every run produced its trajectories
  std::string message;
  double time_s = 0.0;

  bool AllClaimsPass() const;
};

// Runs everything; never throws for a planning failure (statuses and messages instead).
PaperReproduction RunPaperReproduction(const ReproductionConfig& config);

// Claims from finished runs (RunPaperReproduction calls it).
std::vector<ClaimCheck> EvaluateClaims(const ReproductionConfig& config,
                                       const std::vector<EnvironmentRun>& runs);

}  // namespace trajlab
