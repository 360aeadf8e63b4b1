#include "bench/commands/plan_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/commands/arg_parsing.h"
#include "bench/commands/exit_codes.h"
#include "core/build_info.h"
#include "core/map_io/load_map.h"
#include "bench/pipeline/pipeline.h"
#include "bench/pipeline/plan_json.h"
#include "bench/pipeline/plan_report.h"
#include "solvers/qp/qp_json.h"

namespace trajlab {
namespace {

std::string Millis(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f ms", seconds * 1e3);
  return text;
}

void PrintReport(const PlanArgs& args, const PipelineConfig& config, const PreparedMap& prepared,
                 const PlanResult& r, std::ostream& out) {
  out << "plan: config '" << config.name << "' (" << args.config << "), map " << args.map << " ("
      << prepared.map.width() << "×" << prepared.map.height() << " cells at "
      << prepared.map.resolution() << " m), start (" << r.start.x() << ", " << r.start.y()
      << "), goal (" << r.goal.x() << ", " << r.goal.y() << ")\n";
  out << "prepare: " << Millis(prepared.time_s) << " (distance field "
      << Millis(prepared.field_time_s) << ", inflation by " << config.robot.radius << " m "
      << Millis(prepared.inflate_time_s) << ")\n";
  out << FullReport(r);
}

bool WriteText(const std::filesystem::path& path, const std::string& text, std::ostream& err) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << text;
  if (!file) {
    err << "plan: cannot write '" << path.string() << "'\n";
    return false;
  }
  return true;
}

// Writes every output file that has content; false when a file cannot be written.
bool WriteOutputs(const PlanArgs& args, const PipelineConfig& config, const PreparedMap& prepared,
                  const PlanResult& r, std::ostream& out, std::ostream& err) {
  const std::filesystem::path dir(args.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    err << "plan: cannot create '" << args.out_dir << "': " << ec.message() << "\n";
    return false;
  }
  nlohmann::json metrics = PlanResultToJson(r);
  metrics["config"] = {{"name", config.name}, {"file", args.config}, {"merged", config.flow_text}};
  metrics["map"] = {{"file", args.map},
                    {"width", prepared.map.width()},
                    {"height", prepared.map.height()},
                    {"resolution", prepared.map.resolution()},
                    {"prepare_time_s", prepared.time_s},
                    {"field_time_s", prepared.field_time_s},
                    {"inflate_time_s", prepared.inflate_time_s}};
  metrics["build"] = BuildInfoLine();
  std::vector<std::string> written;
  auto write = [&](const char* name, const std::string& text) {
    if (!WriteText(dir / name, text, err)) return false;
    written.push_back(name);
    return true;
  };
  if (!write("metrics.json", metrics.dump(2) + "\n")) return false;
  if (r.stage("search").ran && !write("path.json", PathToJson(r).dump(2) + "\n")) return false;
  if (!write("corridor.json", CorridorToJson(r).dump(2) + "\n")) return false;
  // A failed plan's trajectory (e.g. an iteration-limited QP's) may break its limits or leave
  // its corridor: it is never written, and one left by an earlier run is removed, so that no
  // reader of DIR can take it for a planned trajectory.
  const bool planned = r.has_trajectory() && r.status == Status::kSuccess;
  if (!planned) {
    for (const char* name : {"trajectory.json", "trajectory.csv"}) {
      std::error_code ignored;
      std::filesystem::remove(dir / name, ignored);
    }
    if (r.has_trajectory()) {
      out << "note: no trajectory.json / trajectory.csv written: the plan failed at stage '"
          << r.failed_stage << "'\n";
    }
  }
  if (planned) {
    const nlohmann::json trajectory =
        TrajectoryToJson(r.trajectory, r.control_points.empty() ? nullptr : &r.control_points);
    if (!write("trajectory.json", trajectory.dump(2) + "\n")) return false;
    // At most kMaxCsvRows rows, whatever the duration (absurd limits give absurd durations).
    constexpr double kMaxCsvRows = 1e6;
    const double spacing = std::max(args.csv_spacing, r.trajectory.total_duration() / kMaxCsvRows);
    if (spacing > args.csv_spacing) {
      out << "note: trajectory.csv spacing raised to " << spacing << " s (at most "
          << kMaxCsvRows << " rows)\n";
    }
    std::ostringstream csv;
    WriteTrajectoryCsv(r.trajectory, spacing, csv);
    if (!write("trajectory.csv", csv.str())) return false;
  }
  out << "wrote";
  for (const std::string& name : written) out << " " << (dir / name).string();
  out << "\n";
  return true;
}

}  // namespace

int RunPlanCommand(const PlanArgs& args, std::ostream& out, std::ostream& err) {
  Eigen::Vector2d start, goal;
  std::string error;
  if (!ParsePoint2(args.start, &start, &error)) {
    err << "plan: --start: " << error << "\n";
    return kExitBadInput;
  }
  if (!ParsePoint2(args.goal, &goal, &error)) {
    err << "plan: --goal: " << error << "\n";
    return kExitBadInput;
  }
  if (!(args.csv_spacing > 0.0) || !std::isfinite(args.csv_spacing)) {
    err << "plan: --csv-spacing must be a finite number of seconds > 0, got " << args.csv_spacing
        << "\n";
    return kExitBadInput;
  }
  PipelineConfig config;
  try {
    config = LoadPipelineConfig(args.config);
  } catch (const ConfigError& e) {
    err << "plan: config error: " << e.what() << "\n";
    return kExitBadInput;
  }
  LoadMapOptions map_options;
  map_options.ros.keep_unknown = true;  // the config's map.unknown decides (Prepare)
  map_options.ros.max_cells = config.map.max_cells;
  const ReadResult<GridMap> loaded = LoadMap(args.map, map_options);
  if (!loaded.ok()) {
    err << "plan: --map: " << loaded.message << "\n";
    return kExitBadInput;
  }
  const Pipeline pipeline(config);
  const PreparedMap prepared = pipeline.Prepare(loaded.value);
  const PlanResult result = pipeline.Plan(prepared, start, goal);
  PrintReport(args, config, prepared, result, out);
  if (!args.out_dir.empty() && !WriteOutputs(args, config, prepared, result, out, err)) {
    return kExitBadInput;
  }
  if (!args.export_qp.empty()) {
    QpProblem problem;
    if (!pipeline.BuildFinalQp(result, &problem, &error)) {
      // A plan that failed before its QP is reported as that failure below.
      err << "plan: --export-qp: nothing written: " << error << "\n";
    } else {
      problem.name = "plan " + config.name + " " + args.map + " " + args.start + " -> " + args.goal;
      if (!WriteQpProblemJson(problem, args.export_qp, &error)) {
        err << "plan: --export-qp: " << error << "\n";
        return kExitBadInput;
      }
      out << "wrote " << args.export_qp << " (n = " << problem.num_variables()
          << ", m = " << problem.num_constraints() << ")\n";
    }
  }
  if (result.status == Status::kSuccess) return kExitSuccess;
  err << "plan: stage '" << result.failed_stage << "' failed (" << ToString(result.status)
      << "): " << result.stage(result.failed_stage).message << "\n";
  return result.failed_stage == "input" ? kExitBadInput : kExitFailed;
}

}  // namespace trajlab
