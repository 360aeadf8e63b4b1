// `trajlab plan`: one query through the whole configured pipeline (docs/pipeline.md).
// Prints a brief report (per-stage status and time, cost, violations) and, with --out,
// writes trajectory.json, trajectory.csv, path.json, corridor.json and metrics.json there;
// with --export-qp, the QP of the final bezier_corridor solve (Pipeline::BuildFinalQp).
#pragma once

#include <ostream>
#include <string>

namespace trajlab {

struct PlanArgs {
  std::string config;          // --config FILE: pipeline config (YAML, may include others)
  std::string map;             // --map FILE: ROS map_server .yaml or MovingAI .map
  std::string start;           // --start X,Y: world metres (MovingAI: column,row)
  std::string goal;            // --goal X,Y
  std::string out_dir;         // --out DIR (optional; created if missing)
  double csv_spacing = 0.01;   // --csv-spacing S: seconds between trajectory.csv rows (> 0)
  std::string export_qp;       // --export-qp FILE: the final QP as JSON (docs/qp_format.md)
};

// Exit code: 0 every stage succeeded; 1 a stage failed or the trajectory failed verification
// (the failing stage and its message are printed to `err`); 2 bad input: config error
// (file:line), unreadable map, malformed point, start or goal outside the map or in an
// obstacle of the inflated map, bad --csv-spacing, unwritable --out directory, --export-qp
// with a formulation other than bezier_corridor or an unwritable file.
int RunPlanCommand(const PlanArgs& args, std::ostream& out, std::ostream& err);

}  // namespace trajlab
