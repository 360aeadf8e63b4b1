#include "bench/runner/trajectory_record.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "bench/runner/dashboard_aggregates.h"

namespace trajlab {
namespace {

using nlohmann::json;

// `value` to `per_unit`ths (1000: millimetres); dividing the rounded integer gives the double
// nearest the short decimal, which the JSON writer prints short.
double Rounded(double value, double per_unit) {
  return std::isfinite(value) ? std::round(value * per_unit) / per_unit : 0.0;
}

json Point(const Eigen::Vector2d& p) { return {Rounded(p.x(), 1e3), Rounded(p.y(), 1e3)}; }

}  // namespace

json MapRecordJson(const std::string& name, const GridMap& map) {
  const int factor = std::max(1, (std::max(map.width(), map.height()) + kMaxMapSide - 1) / kMaxMapSide);
  const int width = (map.width() + factor - 1) / factor;
  const int height = (map.height() + factor - 1) / factor;
  std::vector<bool> blocked(static_cast<std::size_t>(width) * height, false);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.IsFree(x, y)) blocked[static_cast<std::size_t>(y / factor) * width + x / factor] = true;
    }
  }
  std::vector<int> runs;
  bool current = false;  // runs start with free cells
  int length = 0;
  for (bool b : blocked) {
    if (b != current) {
      runs.push_back(length);
      current = b;
      length = 0;
    }
    ++length;
  }
  runs.push_back(length);
  return {{"kind", "map"},
          {"map", name},
          {"width", width},
          {"height", height},
          {"resolution", map.resolution() * factor},
          {"origin", {map.origin().x(), map.origin().y()}},
          {"blocked_runs", runs}};
}

json TrajectoryRecordJson(const std::string& run_id, const std::string& variant,
                          const std::string& map, const PlanResult& result,
                          const KinematicLimits& limits) {
  json path = json::array(), boxes = json::array(), xy = json::array(), speed = json::array(),
       acceleration = json::array();
  for (const Eigen::Vector2d& p : result.simplified.waypoints) path.push_back(Point(p));
  if (result.has_corridor()) {
    for (const Eigen::AlignedBox2d& b : result.corridor.corridor.boxes) {
      boxes.push_back({Rounded(b.min().x(), 1e3), Rounded(b.min().y(), 1e3),
                       Rounded(b.max().x(), 1e3), Rounded(b.max().y(), 1e3)});
    }
  }
  double duration = 0.0;
  if (result.has_trajectory()) {
    duration = result.trajectory.total_duration();
    for (int i = 0; i < kTrajectorySamples; ++i) {
      const double t = duration * i / (kTrajectorySamples - 1);
      xy.push_back(Point(result.trajectory.Evaluate(t, 0)));
      speed.push_back(Rounded(result.trajectory.Evaluate(t, 1).cwiseAbs().maxCoeff(), 1e4));
      acceleration.push_back(Rounded(result.trajectory.Evaluate(t, 2).cwiseAbs().maxCoeff(), 1e4));
    }
  }
  return {{"kind", "run"},
          {"run_id", run_id},
          {"variant", variant},
          {"map", map},
          {"status", ToString(result.status)},
          {"v_max", limits.v_max},
          {"a_max", limits.a_max},
          {"path", path},
          {"boxes", boxes},
          {"duration_s", duration},
          {"xy", xy},
          {"speed", speed},
          {"acceleration", acceleration}};
}

SavedTrajectories ReadSavedTrajectories(const std::string& dir,
                                        const std::set<std::string>& instances) {
  SavedTrajectories saved;
  std::ifstream in(std::filesystem::path(dir) / kTrajectoriesFileName, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline: a write cut short
    if (line.empty()) continue;
    const json record = json::parse(line, nullptr, /*allow_exceptions=*/false);
    const std::string kind = record.is_object() ? record.value("kind", "") : "";
    if (kind == "map" && record.contains("map") && record["map"].is_string()) {
      saved.maps[record["map"].get<std::string>()] = record;
    } else if (kind == "run" && record.contains("run_id") && record["run_id"].is_string()) {
      if (instances.count(InstanceOfRunId(record["run_id"].get<std::string>())) != 0) {
        saved.runs.push_back(record);
      }
    } else {
      ++saved.bad_lines;
    }
  }
  return saved;
}

}  // namespace trajlab
