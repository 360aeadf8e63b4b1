// The files behind every figure of `trajlab reproduce paper` and its claims
// (docs/reproduction.md lists them). Under the output directory:
//
//   manifest.json            what was run (configs, build, environments, file names)
//   claims.json, claims.md   the claims (1)-(6) with numbers and pass/fail
//   data/<env>/map.pgm + map.yaml   the generated home as a ROS map_server map (loadable by
//                            `trajlab plan --map`), home.json its furniture, rooms, doors,
//                            start and goal
//   data/<env>/path.json, corridor.json        A* path and waypoints, corridor boxes (Figs. 4-5 b, c)
//   data/<env>/trajectory_<run>.csv / .json    run = bezier (the paper's), uniform, min_snap:
//                            t,x,y,vx,vy,ax,ay samples and the exact segments
//   data/<env>/profiles.json the uniform and trapezoidal velocity profiles on the corridor's
//                            segment points (Fig. 3 a, b)
//   data/<env>/excursion.json  the min_snap and Bezier trajectories against map and corridor:
//                            collision and corridor-exit intervals (overshoot figure)
//   data/<env>/metrics_<run>.json   PlanResultToJson of each run
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/reproduce/paper_reproduction.h"
#include "core/grid_map.h"

namespace trajlab {

// Binary PGM (P5) in ROS map_server's convention: image row 0 is the top row (y = H-1);
// free 254, occupied 0, unknown 205.
std::string GridMapToPgm(const GridMap& map);

nlohmann::json ExcursionToJson(const Excursion& excursion);
nlohmann::json ClaimsToJson(const PaperReproduction& reproduction);
// The claims as a Markdown table (one row per claim and environment) with a summary line:
// what claims.md holds and what the command prints.
std::string ClaimsMarkdown(const PaperReproduction& reproduction);

// Writes every file listed above into `out_dir` (created if missing). Returns false with a
// message naming the file on the first write error; `written` gets the relative paths.
bool WriteReproductionData(const PaperReproduction& reproduction, const std::string& out_dir,
                           std::vector<std::string>* written, std::string* message);

}  // namespace trajlab
