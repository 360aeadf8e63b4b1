#include "bench/commands/corridor_command.h"

#include <cmath>
#include <fstream>
#include <iomanip>

#include <nlohmann/json.hpp>

#include "bench/commands/arg_parsing.h"
#include "bench/commands/exit_codes.h"
#include "core/inflation.h"
#include "core/map_io/load_map.h"
#include "core/status.h"
#include "frontends/corridor/box_inflation.h"
#include "frontends/search/astar.h"
#include "frontends/search/path_search.h"

namespace trajlab {
namespace {

nlohmann::json ToJson(const CorridorArgs& args, const Eigen::Vector2d& start,
                      const Eigen::Vector2d& goal, const SearchResult& path,
                      const CorridorResult& corridor) {
  nlohmann::json boxes = nlohmann::json::array();
  const Corridor& c = corridor.corridor;
  for (int j = 0; j < c.size(); ++j) {
    const CellBox& cells = c.cell_boxes[j];
    boxes.push_back({{"min", {c.boxes[j].min().x(), c.boxes[j].min().y()}},
                     {"max", {c.boxes[j].max().x(), c.boxes[j].max().y()}},
                     {"cells", {cells.min_x, cells.min_y, cells.max_x, cells.max_y}}});
  }
  nlohmann::json waypoints = nlohmann::json::array();
  const Eigen::Matrix2Xd w = c.Waypoints(start, goal);
  for (Eigen::Index j = 0; j < w.cols(); ++j) waypoints.push_back({w(0, j), w(1, j)});
  nlohmann::json json;
  json["map"] = args.map;
  json["start"] = {start.x(), start.y()};
  json["goal"] = {goal.x(), goal.y()};
  json["radius"] = args.radius;
  json["max_half_size"] = args.max_half_size;
  json["generator"] = "box_inflation";
  json["search"] = {{"type", "astar"},
                    {"cells", path.cells.size()},
                    {"length", path.length},
                    {"time_s", path.time_s}};
  json["candidate_boxes"] = corridor.candidate_boxes;
  json["boxes"] = boxes;
  json["waypoints"] = waypoints;  // start, junction centres, goal
  json["time_s"] = corridor.time_s;
  return json;
}

}  // namespace

int RunCorridorCommand(const CorridorArgs& args, std::ostream& out, std::ostream& err) {
  Eigen::Vector2d start;
  Eigen::Vector2d goal;
  std::string error;
  if (!ParsePoint2(args.start, &start, &error)) {
    err << "corridor: --start: " << error << "\n";
    return kExitBadInput;
  }
  if (!ParsePoint2(args.goal, &goal, &error)) {
    err << "corridor: --goal: " << error << "\n";
    return kExitBadInput;
  }
  if (!std::isfinite(args.radius) || args.radius < 0.0) {
    err << "corridor: --radius must be a finite value >= 0 m, got " << args.radius << "\n";
    return kExitBadInput;
  }
  BoxInflationOptions box_options;
  box_options.max_half_size = args.max_half_size;
  if (!box_options.IsValid(&error)) {
    err << "corridor: --max-half-size: " << error << "\n";
    return kExitBadInput;
  }
  const ReadResult<GridMap> loaded = LoadMap(args.map);
  if (!loaded.ok()) {
    err << "corridor: --map: " << loaded.message << "\n";
    return kExitBadInput;
  }
  const GridMap& map = loaded.value;
  const GridMap inflated = InflateObstacles(map, args.radius);
  for (const auto& [name, point] : {std::pair<const char*, const Eigen::Vector2d&>{"start", start},
                                    std::pair<const char*, const Eigen::Vector2d&>{"goal", goal}}) {
    if (!map.ContainsWorld(point)) {
      err << "corridor: the " << name << " (" << point.x() << ", " << point.y()
          << ") lies outside the map\n";
      return kExitBadInput;
    }
    const Cell cell = map.WorldToCell(point);
    if (!inflated.IsFree(cell)) {
      err << "corridor: the " << name << " " << DescribeCell(map, cell) << " is "
          << (map.IsFree(cell) ? "within the robot radius of an obstacle"
                               : "inside an obstacle")
          << " (radius " << args.radius << " m)\n";
      return kExitBadInput;
    }
  }
  AStarSearch astar;
  const SearchResult path = astar.Search(inflated, map.WorldToCell(start), map.WorldToCell(goal));
  if (path.status == Status::kInvalidInput) {
    err << "corridor: " << path.message << "\n";
    return kExitBadInput;
  }
  if (!Succeeded(path.status)) {
    err << "corridor: no path on the map inflated by " << args.radius << " m: "
        << ToString(path.status) << ": " << path.message << "\n";
    return kExitFailed;
  }
  const CorridorResult corridor = BoxInflationCorridor(box_options).Generate(inflated, path.cells);
  if (!Succeeded(corridor.status)) {
    err << "corridor: " << ToString(corridor.status) << ": " << corridor.message << "\n";
    return kExitFailed;
  }

  const Corridor& c = corridor.corridor;
  out << std::setprecision(9);
  out << "corridor: " << c.size() << " boxes of " << corridor.candidate_boxes
      << " candidates (box_inflation, radius " << args.radius
      << " m, max half size " << args.max_half_size << " m), path " << path.cells.size()
      << " cells / " << path.length << " m, search " << path.time_s * 1e3 << " ms, corridor "
      << corridor.time_s * 1e3 << " ms\n";
  for (int j = 0; j < c.size(); ++j) {
    const CellBox& cells = c.cell_boxes[j];
    out << "box " << j << ": x [" << c.boxes[j].min().x() << ", " << c.boxes[j].max().x()
        << "] y [" << c.boxes[j].min().y() << ", " << c.boxes[j].max().y() << "] m, cells ("
        << cells.min_x << ", " << cells.min_y << ")-(" << cells.max_x << ", " << cells.max_y
        << ")\n";
  }
  if (!args.json_path.empty()) {
    std::ofstream file(args.json_path);
    if (!file) {
      err << "corridor: cannot write '" << args.json_path << "'\n";
      return kExitBadInput;
    }
    file << ToJson(args, start, goal, path, corridor).dump(2) << "\n";
    if (!file) {
      err << "corridor: writing '" << args.json_path << "' failed\n";
      return kExitBadInput;
    }
    out << "wrote " << args.json_path << "\n";
  }
  return kExitSuccess;
}

}  // namespace trajlab
