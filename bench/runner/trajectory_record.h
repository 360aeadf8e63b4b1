// What `trajlab bench --save-trajectories` keeps for the dashboard's drill-down
// (docs/dashboard.md): DIR/trajectories.jsonl, one JSON line per map ("kind": "map", its
// occupancy run-length encoded, at most kMaxMapSide cells a side) and one per run ("kind":
// "run": the simplified path, the corridor boxes and the trajectory sampled at
// kTrajectorySamples instants with its speed and acceleration, against the robot's limits).
// Positions are rounded to the millimetre, so that a run takes a few kB.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/grid_map.h"
#include "core/kinematic_limits.h"
#include "bench/pipeline/pipeline.h"

namespace trajlab {

inline constexpr const char* kTrajectoriesFileName = "trajectories.jsonl";
inline constexpr int kTrajectorySamples = 120;
inline constexpr int kMaxMapSide = 256;

// {"kind": "map", "map", "width", "height" (cells after coarsening), "resolution" (m per
// coarse cell), "origin" [x, y], "blocked_runs": lengths of alternating free / blocked runs in
// row-major order from the bottom row, starting with free}. A coarse cell is blocked when any
// of its cells is not free.
nlohmann::json MapRecordJson(const std::string& name, const GridMap& map);

// {"kind": "run", "run_id", "variant", "map", "status", "v_max", "a_max", "path" [[x, y]…],
// "boxes" [[x_min, y_min, x_max, y_max]…], "duration_s", "xy" [[x, y]…], "speed" (max over the
// axes of |v|, the quantity v_max bounds), "acceleration" (the same for a)}: empty lists for
// stages that did not run.
nlohmann::json TrajectoryRecordJson(const std::string& run_id, const std::string& variant,
                                    const std::string& map, const PlanResult& result,
                                    const KinematicLimits& limits);

struct SavedTrajectories {
  nlohmann::json maps = nlohmann::json::object();  // map name -> map record
  std::vector<nlohmann::json> runs;                // run records of the instances asked for
  int bad_lines = 0;                               // complete lines that are not a record
};

// Reads dir/trajectories.jsonl keeping only the runs whose instance (InstanceOfRunId) is in
// `instances`, and the maps; a missing file gives nothing, a partial last line is ignored.
SavedTrajectories ReadSavedTrajectories(const std::string& dir,
                                        const std::set<std::string>& instances);

}  // namespace trajlab
