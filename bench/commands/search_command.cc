#include "bench/commands/search_command.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/commands/arg_parsing.h"
#include "bench/commands/exit_codes.h"
#include "core/inflation.h"
#include "core/stopwatch.h"
#include "core/map_io/load_map.h"
#include "core/map_io/movingai_map.h"
#include "frontends/search/search_registry.h"

namespace trajlab {

namespace {

constexpr double kScenarioTolerance = 1e-5;  // relative; the .scen files print ~6 digits

nlohmann::json CellJson(const Cell& c) { return nlohmann::json::array({c.x, c.y}); }
nlohmann::json PointJson(const Eigen::Vector2d& p) { return nlohmann::json::array({p.x(), p.y()}); }

bool WriteJson(const std::string& path, const nlohmann::json& json, std::ostream& err) {
  std::ofstream file(path);
  if (file) file << json.dump(2) << "\n";
  if (!file) {
    err << "error: cannot write JSON to '" << path << "'\n";
    return false;
  }
  return true;
}

// The cell an argument names: world metres on ROS maps, integer cell indices on MovingAI
// maps (whose resolution 1 and origin (0, 0) make the two coincide).
bool ParseEndpoint(const std::string& text, const char* which, MapFormat format,
                   const GridMap& map, Cell* cell, std::string* error) {
  Eigen::Vector2d point;
  if (!ParsePoint2(text, &point, error)) {
    *error = std::string("--") + which + ": " + *error;
    return false;
  }
  if (format == MapFormat::kMovingAi &&
      (point.x() != std::floor(point.x()) || point.y() != std::floor(point.y()) ||
       std::abs(point.x()) > 1e9 || std::abs(point.y()) > 1e9)) {
    *error = std::string("--") + which + " '" + text +
             "': MovingAI maps take integer cell coordinates x,y (column, row)";
    return false;
  }
  if (!map.ContainsWorld(point)) {
    char where[200];
    std::snprintf(where, sizeof(where), "--%s (%g, %g) is outside the map [%g, %g] x [%g, %g]%s",
                  which, point.x(), point.y(), map.MinCorner().x(), map.MaxCorner().x(),
                  map.MinCorner().y(), map.MaxCorner().y(),
                  format == MapFormat::kRosYaml ? " m" : " (cells)");
    *error = where;
    return false;
  }
  *cell = map.WorldToCell(point);
  return true;
}

int ExitCodeOf(Status status) {
  if (status == Status::kSuccess) return kExitSuccess;
  if (status == Status::kInvalidInput) return kExitBadInput;
  return kExitFailed;
}

std::unique_ptr<PathSearch> CreateSearch(const std::string& name, int connectivity,
                                         std::ostream& err) {
  if (!PathSearchRegistry().Contains(name)) {
    err << "error: unknown path search '" << name << "'; available: "
        << PathSearchRegistry().NameList() << "\n";
    return nullptr;
  }
  std::unique_ptr<PathSearch> search = PathSearchRegistry().Create(name);
  SearchOptions options;
  options.connectivity = connectivity;
  std::string why;
  if (!search->SetOptions(options, &why)) {
    err << "error: " << why << "\n";
    return nullptr;
  }
  return search;
}

}  // namespace

int RunSearchCommand(const SearchArgs& args, std::ostream& out, std::ostream& err) {
  const Stopwatch total;  // the command's work: map load, inflation, search, simplification
  std::unique_ptr<PathSearch> search = CreateSearch(args.search, args.connectivity, err);
  if (search == nullptr) return kExitBadInput;
  if (!PathSimplifierRegistry().Contains(args.simplifier)) {
    err << "error: unknown path simplifier '" << args.simplifier << "'; available: "
        << PathSimplifierRegistry().NameList() << "\n";
    return kExitBadInput;
  }
  if (!(args.radius >= 0.0) || !std::isfinite(args.radius)) {
    err << "error: --radius must be a finite number of metres >= 0\n";
    return kExitBadInput;
  }
  MapFormat format;
  std::string why;
  if (!MapFormatOf(args.map_path, &format, &why)) {
    err << "error: --map: " << why << "\n";
    return kExitBadInput;
  }
  ReadResult<GridMap> loaded = LoadMap(args.map_path);
  if (!loaded.ok()) {
    err << "error: " << loaded.message << "\n";
    return kExitBadInput;
  }
  Cell start;
  Cell goal;
  if (!ParseEndpoint(args.start, "start", format, loaded.value, &start, &why) ||
      !ParseEndpoint(args.goal, "goal", format, loaded.value, &goal, &why)) {
    err << "error: " << why << "\n";
    return kExitBadInput;
  }
  const GridMap map =
      args.radius > 0.0 ? InflateObstacles(loaded.value, args.radius) : std::move(loaded.value);

  SearchResult result = search->Search(map, start, goal);
  if (result.status == Status::kInvalidInput && args.radius > 0.0) {
    result.message += " (after inflating obstacles by " + std::to_string(args.radius) + " m)";
  }
  SimplifiedPath sparse;
  if (result.status == Status::kSuccess) {
    sparse = PathSimplifierRegistry().Create(args.simplifier)->Simplify(map, result.cells);
    if (sparse.status != Status::kSuccess) {  // a search returned a path invalid on its map
      err << "error: simplification failed: " << sparse.message << "\n";
      return kExitFailed;
    }
  }

  // time = the Search() call alone (wall): validation, the first use's per-map preparation
  // (padded grid, jump tables), the search, path extraction. total = everything above
  // from reading the map on (not process start-up).
  char line[256];
  std::snprintf(line, sizeof(line),
                "status: %s, length: %.6g m, cells: %zu, waypoints: %zu, expansions: %zu, "
                "time: %.3f ms, total: %.3f ms",
                ToString(result.status), result.length, result.cells.size(),
                sparse.waypoints.size(), result.expansions, result.time_s * 1e3,
                total.Seconds() * 1e3);
  out << line << "\n";
  if (result.status != Status::kSuccess) err << "error: " << result.message << "\n";

  if (!args.json_path.empty()) {
    nlohmann::json json;
    json["map"] = args.map_path;
    json["map_format"] = ToString(format);
    json["search"] = args.search;
    json["simplifier"] = args.simplifier;
    json["connectivity"] = args.connectivity;
    json["radius"] = args.radius;
    json["start_cell"] = CellJson(start);
    json["goal_cell"] = CellJson(goal);
    json["status"] = ToString(result.status);
    json["message"] = result.message;
    json["length"] = result.length;
    json["expansions"] = result.expansions;
    json["time_s"] = result.time_s;
    json["total_time_s"] = total.Seconds();
    nlohmann::json cells = nlohmann::json::array();
    for (const Cell& c : result.cells) cells.push_back(CellJson(c));
    json["cells"] = cells;
    nlohmann::json waypoints = nlohmann::json::array();
    for (const Eigen::Vector2d& p : sparse.waypoints) waypoints.push_back(PointJson(p));
    json["waypoints"] = waypoints;  // sparse, after simplification (metres)
    json["simplified_length"] = sparse.length;
    if (!WriteJson(args.json_path, json, err)) return kExitBadInput;
  }
  return ExitCodeOf(result.status);
}

int RunScenCommand(const ScenArgs& args, std::ostream& out, std::ostream& err) {
  std::unique_ptr<PathSearch> search = CreateSearch(args.search, 8, err);
  if (search == nullptr) return kExitBadInput;
  if (args.max < 0) {
    err << "error: --max must be >= 0 (0 = all scenarios)\n";
    return kExitBadInput;
  }
  ReadResult<GridMap> map = ReadMovingAiMap(args.map_path);
  if (!map.ok()) {
    err << "error: " << map.message << "\n";
    return kExitBadInput;
  }
  ReadResult<std::vector<MovingAiScenario>> scenarios = ReadMovingAiScenarios(args.scen_path);
  if (!scenarios.ok()) {
    err << "error: " << scenarios.message << "\n";
    return kExitBadInput;
  }
  std::size_t count = scenarios.value.size();
  if (args.max > 0 && static_cast<std::size_t>(args.max) < count) count = args.max;
  std::string why;
  for (std::size_t i = 0; i < count; ++i) {
    if (!ScenarioFitsMap(scenarios.value[i], map.value, &why)) {
      err << "error: " << why << "\n";
      return kExitBadInput;
    }
  }

  std::size_t mismatches = 0;
  double max_rel_error = 0.0;
  nlohmann::json records = nlohmann::json::array();
  for (std::size_t i = 0; i < count; ++i) {
    const MovingAiScenario& s = scenarios.value[i];
    const SearchResult r = search->Search(map.value, s.start, s.goal);
    double rel_error = 0.0;
    bool mismatch = false;
    if (r.status == Status::kSuccess) {
      rel_error = std::abs(r.length - s.optimal_length) /
                  (s.optimal_length > 0.0 ? s.optimal_length : 1.0);
      max_rel_error = std::max(max_rel_error, rel_error);
      mismatch = rel_error > kScenarioTolerance;
    } else {
      mismatch = true;  // every scenario of a .scen file has a path
    }
    mismatches += mismatch;
    if (!args.json_path.empty()) {
      nlohmann::json record;
      record["line"] = s.line;
      record["bucket"] = s.bucket;
      record["start"] = CellJson(s.start);
      record["goal"] = CellJson(s.goal);
      record["reference_length"] = s.optimal_length;
      record["length"] = r.length;
      record["rel_error"] = r.status == Status::kSuccess ? nlohmann::json(rel_error)
                                                         : nlohmann::json(nullptr);
      record["mismatch"] = mismatch;
      record["status"] = ToString(r.status);
      if (!r.message.empty()) record["message"] = r.message;
      record["expansions"] = r.expansions;
      record["time_s"] = r.time_s;
      records.push_back(record);
    }
  }

  char line[160];
  std::snprintf(line, sizeof(line), "scenarios: %zu, mismatches: %zu, max_rel_error: %.3g",
                count, mismatches, max_rel_error);
  out << line << "\n";
  if (!args.json_path.empty()) {
    nlohmann::json json;
    json["map"] = args.map_path;
    json["scen"] = args.scen_path;
    json["search"] = args.search;
    json["tolerance"] = kScenarioTolerance;
    json["scenarios"] = count;
    json["mismatches"] = mismatches;
    json["max_rel_error"] = max_rel_error;
    json["records"] = records;
    if (!WriteJson(args.json_path, json, err)) return kExitBadInput;
  }
  return mismatches == 0 ? kExitSuccess : kExitFailed;
}

}  // namespace trajlab
